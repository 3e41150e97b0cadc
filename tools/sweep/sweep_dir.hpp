// augplan sweep — the sweep folder: what a sweep is (sweep.json, cells.jsonl) and the state of
// each cell (DIR/<index>/DONE or FAILED). Every file is written atomically (temp + rename), so
// a killed sweep leaves either the old or the new file, never half of one.
//
//   DIR/sweep.json        the grid, run settings and command (for resume, --status, collect)
//   DIR/cells.jsonl       one JSON object per cell: index, trial, seed, values, overrides
//   DIR/events.log        append-only: "<unix time> start|done|failed <index> ..." per attempt
//   DIR/<index>/          resolved.yaml, metrics.json, timing.json, log.txt, files the stages
//                         write, and last DONE (exit status, wall time) or FAILED (reason)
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
SweepSpec sweep_from_json(const nlohmann::json& j);
nlohmann::json to_json(const Cell& c, const Grid& g);

/// True when `a` and `b` describe the same cells (pipeline, overrides, axes, trials, seed, ticks).
bool same_cells(const SweepSpec& a, const SweepSpec& b);

/// Writes sweep.json and cells.jsonl (and creates every DIR/<index>/).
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
/// read_sweep + read_cells. Throws std::runtime_error naming the file.
SweepFolder read_sweep_folder(const std::filesystem::path& dir);
/// The same for command-line tools: nullopt after printing "error: ..." to stderr.
std::optional<SweepFolder> read_sweep_folder_or_report(const std::filesystem::path& dir);

enum class CellState { Pending, Running, Done, Failed };
const char* to_string(CellState s);

std::filesystem::path cell_dir(const std::filesystem::path& dir, int index);
/// From the files only: DONE -> Done, FAILED -> Failed, log.txt.part (a run in progress or one
/// killed with the sweep) -> Running, else Pending.
CellState cell_state(const std::filesystem::path& dir, int index);
/// The DONE or FAILED record, or null.
nlohmann::json cell_record(const std::filesystem::path& dir, int index);

/// Appends one line to DIR/events.log (O_APPEND: lines from parallel cells never interleave).
void append_event(const std::filesystem::path& dir, const std::string& line);

std::string read_text(const std::filesystem::path& file);

}  // namespace augplan::sweep
