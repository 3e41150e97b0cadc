// augplan sweep — the sweep folder: what a sweep is (sweep.json, cells.jsonl) and the state of
// each cell (DIR/<index>/DONE or FAILED). Every file is written atomically (temp + rename), so
// a killed sweep leaves either the old or the new file, never half of one.
//
//   DIR/sweep.json        the grid, run settings and command (for resume, --status, collect)
//   DIR/cells.jsonl       one JSON object per cell: index, trial, seed, values, overrides
//   DIR/events.log        append-only: "<unix time> start|done|failed <index> ..." per attempt
//   DIR/<index>/          resolved.yaml, metrics.json, timing.json, log.txt, files the stages
//                         write, and last DONE (exit status, wall time) or FAILED (reason);
//                         created when the cell runs (or by the Slurm backend, for slurm.out)
//   DIR/slurm/            sweep.sbatch and job ids (Slurm backend)
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "grid.hpp"

namespace augplan::sweep {

/// How each cell runs (same for every cell).
struct RunSettings {
  std::optional<long long> max_ticks;  // augplan run --ticks
  int threads = 1;                     // augplan run --threads
  double timeout_s = 0;                // per cell wall-clock limit; 0 = none
  std::vector<std::filesystem::path> plugin_paths;  // absolute
};

struct SweepSpec {
  Grid grid;
  RunSettings run;
  std::string command;  // as typed, for the record
  int cells = 0;
};

nlohmann::json to_json(const SweepSpec& s);
/// Throws std::runtime_error "not an augplan sweep ..." or naming the field with the wrong type.
SweepSpec sweep_from_json(const nlohmann::json& j);
nlohmann::json to_json(const Cell& c, const Grid& g);

/// True when `a` and `b` describe the same cells (pipeline, overrides, axes, trials, seed, ticks).
bool same_cells(const SweepSpec& a, const SweepSpec& b);

/// Writes sweep.json and cells.jsonl (the cell folders are made when a cell runs).
void write_sweep(const std::filesystem::path& dir, const SweepSpec& spec, const std::vector<Cell>& cells);
/// Rewrites sweep.json only (e.g. a new timeout or a Slurm job id); `extra` keys are kept.
void update_sweep_json(const std::filesystem::path& dir, const nlohmann::json& j);
nlohmann::json read_sweep_json(const std::filesystem::path& dir);
/// Throws std::runtime_error naming the file when the folder holds no (readable) sweep.
SweepSpec read_sweep(const std::filesystem::path& dir);
std::vector<Cell> read_cells(const std::filesystem::path& dir, const Grid& grid);

/// A sweep folder's definition and its cells, as written by write_sweep.
struct SweepFolder {
  SweepSpec spec;
  std::vector<Cell> cells;
};
/// read_sweep + read_cells, and cells.jsonl must list sweep.json's number of cells. Throws
/// std::runtime_error naming the file.
SweepFolder read_sweep_folder(const std::filesystem::path& dir);
/// The same for command-line tools: nullopt after printing "error: ..." to stderr.
std::optional<SweepFolder> read_sweep_folder_or_report(const std::filesystem::path& dir);

enum class CellState { Pending, Running, Done, Failed };
const char* to_string(CellState s);

std::filesystem::path cell_dir(const std::filesystem::path& dir, int index);
/// From the files only: a DONE record (see done_record) -> Done, FAILED -> Failed, log.txt.part
/// (a run in progress or one killed with the sweep) -> Running, else Pending.
CellState cell_state(const std::filesystem::path& dir, int index);
/// DIR/<index>/DONE when it is a regular file holding a done record ({"status": "done", ...});
/// nullopt otherwise, with a warning (once per file) naming it when it exists but is not one, so
/// that a DONE folder or a half-written DONE never counts as done.
std::optional<nlohmann::json> done_record(const std::filesystem::path& dir, int index);
/// The DONE or FAILED record (an object; "reason" and "error" are strings when present), or null.
nlohmann::json cell_record(const std::filesystem::path& dir, int index);

/// Appends one line to DIR/events.log (O_APPEND: lines from parallel cells never interleave).
void append_event(const std::filesystem::path& dir, const std::string& line);

/// Throws std::runtime_error naming the file (missing, a directory, unreadable).
std::string read_text(const std::filesystem::path& file);
/// read_text + JSON parse; a parse error is "FILE: parse error at line L, column C: ...".
nlohmann::json read_json_file(const std::filesystem::path& file);
/// A JSON library error's text without its "[json.exception.NAME] " prefix.
std::string json_error_text(const std::exception& e);

}  // namespace augplan::sweep
