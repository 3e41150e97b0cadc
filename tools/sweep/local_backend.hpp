// augplan sweep — the local backend: a pool of `augplan run-cell` processes on this machine.
#pragma once

#include <filesystem>
#include <vector>

#include "run_cell.hpp"
#include "sweep_dir.hpp"

namespace augplan::sweep {

struct LocalOptions {
  int jobs = 0;                  // parallel cells; 0 = number of cores
  bool retry_failed = true;      // run FAILED cells again
  double progress_interval_s = 10;  // plain progress lines when stderr is not a terminal
  std::filesystem::path self_exe;   // the augplan binary (run-cell)
  int cells_per_process = 0;        // consecutive pending cells per run-cell process; 0 = automatic
};

/// Runs every cell that is not DONE (nor FAILED, without retry_failed); DONE cells are skipped,
/// so rerunning resumes. Batches of consecutive pending cells run in one run-cell process each
/// (run_cells: one worker, per-cell records and timeouts); the supervisors die with the sweep
/// (kill -9 loses only the cells in flight, which stay pending). Prints a summary; returns 0
/// when every cell is done, 1 when any failed, 130 when interrupted (SIGINT/SIGTERM).
int run_local(const std::filesystem::path& dir, const SweepSpec& spec, const std::vector<Cell>& cells,
              const LocalOptions& options);

/// "12 done, 1 failed (cells 4), 3 pending" plus one line per failed cell (reason, log).
std::string failure_summary(const std::filesystem::path& dir, const std::vector<Cell>& cells, int max_listed = 10);

}  // namespace augplan::sweep
