// augplan sweep — the Slurm backend: one job array whose tasks run `augplan run-cell`.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "sweep_dir.hpp"

namespace augplan::sweep {

struct SlurmOptions {
  int array_limit = 0;       // %K: at most K tasks at once; 0 = no limit
  int cells_per_task = 1;    // >1: each task runs a chunk of consecutive cells
  std::vector<std::string> sbatch_args;  // extra "#SBATCH ..." lines (--partition=..., --time=...)
  bool dry_run = false;      // write DIR/slurm/sweep.sbatch only
  bool retry_failed = true;
  std::filesystem::path self_exe;
};

/// Why `arg` cannot be an extra "#SBATCH" line (empty when it can): it must be one sbatch option
/// starting with '-', without a newline, carriage return or NUL (each would start a new line of
/// the script, run by the shell), and not --array/-a (the sweep writes its own array).
std::string sbatch_arg_problem(const std::string& arg);

/// "0-3,7,9-12": sorted task ids as Slurm's --array list.
std::string array_ranges(const std::vector<int>& ids);

/// Writes DIR/slurm/sweep.sbatch for the cells still to run and submits it with
/// `sbatch --parsable` (unless dry_run); records the job id in sweep.json ("slurm_jobs") and
/// DIR/slurm/job_ids. Returns 0 on success (or nothing to do), 1 when sbatch failed.
int submit_slurm(const std::filesystem::path& dir, const SweepSpec& spec, const std::vector<Cell>& cells,
                 const SlurmOptions& options);

/// The recorded Slurm jobs of DIR with tasks still queued or running ("123 (4 PENDING, 2 RUNNING)"),
/// empty when none is or squeue is not available. Throws std::runtime_error naming sweep.json when
/// a recorded job id is not one (digits and '_').
std::string active_slurm_jobs(const std::filesystem::path& dir);

/// `augplan sweep --status DIR`: counts from DONE/FAILED files, the failed cells' reasons, and
/// the recorded jobs' task states from squeue when it is available. With wait_s > 0, polls until
/// nothing is left to run (or squeue shows the jobs gone) or wait_s passed.
/// Exit status: 0 all done, 1 some failed (and none left), 3 not finished.
int sweep_status(const std::filesystem::path& dir, double wait_s);

}  // namespace augplan::sweep
