// augplan sweep — `augplan run-cell DIR --cell I` / `--cells A-B,...`: runs cells of a sweep,
// each in its own folder.
//
// The calling process supervises: it forks a worker (its own process group, killed when the
// supervisor dies) that resolves the pipeline with the cell's overrides and seed, writes
// resolved.yaml, runs it with DIR/<I>/ as output folder and writes metrics.json and timing.json;
// the worker's stdout/stderr go to log.txt.part. The supervisor enforces the per-cell timeout
// (SIGTERM to the group, SIGKILL 1 s later), renames the log to log.txt and writes DONE (exit
// status, wall time) or FAILED (reason: exit code, signal, timeout) last. SIGTERM/SIGINT to the
// supervisor (Ctrl-C, scancel) kill the worker and leave the cell pending, not failed.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace augplan::sweep {

struct RunCellOptions {
  bool force = false;        // run even when DONE
  bool skip_failed = false;  // leave FAILED cells alone (exit 0)
  bool quiet = false;        // no line on stdout
  std::string log_level = "info";
};

/// Exit status: 0 done (or skipped), 1 failed, 2 bad sweep folder or cell index, 128+N when
/// interrupted by signal N.
int run_cell(const std::filesystem::path& dir, int index, const RunCellOptions& options);

/// `run-cell DIR --cells 3-9,12`: the cells in order in ONE worker process (plugins loaded once,
/// worlds, maps and network sessions shared through the process's ResourceCache), each with its
/// own folder, log, DONE/FAILED and per-cell timeout exactly as run_cell. When the worker dies in
/// a cell (crash, timeout), that cell is FAILED and a fresh worker runs the rest, so no finished
/// cell is lost and a rerun runs only what is missing. Exit status as run_cell (1: any failed).
int run_cells(const std::filesystem::path& dir, const std::vector<int>& indices, const RunCellOptions& options);

/// `run-cell DIR --cells TEXT`: run_cells with parse_cell_list(TEXT, the folder's cell count);
/// a bad list is exit status 2.
int run_cell_list(const std::filesystem::path& dir, const std::string& text, const RunCellOptions& options);

/// "3-9,12" -> {3, ..., 9, 12}, each index once, in the order given. Indices must be below
/// `cell_count` (checked before a range is expanded). Throws std::invalid_argument naming the
/// bad part.
std::vector<int> parse_cell_list(const std::string& text, int cell_count);

/// Exit codes of the worker, as `augplan run` uses them.
std::string describe_exit_code(int code);

}  // namespace augplan::sweep
