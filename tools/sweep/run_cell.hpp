// augplan sweep — `augplan run-cell DIR --cell I`: runs one cell of a sweep in its own folder.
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

/// Exit codes of the worker, as `augplan run` uses them.
std::string describe_exit_code(int code);

}  // namespace augplan::sweep
