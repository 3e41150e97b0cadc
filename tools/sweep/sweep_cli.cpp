#include "sweep_cli.hpp"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <limits>
#include <set>

#include "augplan/runtime/graph.hpp"
#include "augplan/runtime/pipeline_loader.hpp"
#include "augplan/runtime/plugin_registry.hpp"
#include "grid.hpp"
#include "local_backend.hpp"
#include "run_cell.hpp"
#include "slurm_backend.hpp"
#include "sweep_dir.hpp"
#include "sweep_lock.hpp"

namespace augplan::sweep {
namespace fs = std::filesystem;

struct SweepCommands {
  CLI::App* sweep = nullptr;
  CLI::App* run_cell = nullptr;
  CLI::App* collect = nullptr;
  std::vector<fs::path>* plugin_paths = nullptr;
  std::string* log_level = nullptr;
  // sweep
  std::vector<std::string> args;
  bool multirun = false;
  std::optional<fs::path> sweep_file;
  std::optional<int> trials;
  std::optional<long long> seed;
  fs::path out;
  std::string backend = "local";
  int jobs = 0;
  double timeout_s = 0;
  std::optional<long long> ticks;
  int threads = 1;
  bool no_retry_failed = false;
  int cells_per_task = 1;
  int trials_per_process = 0;  // local: consecutive cells one worker runs; 0 = automatic
  std::vector<std::string> slurm_args;
  bool dry_run = false;
  bool validate_all = false;
  long long max_cells = kDefaultMaxCells;
  std::optional<fs::path> status_dir;
  double wait_s = 0;
  double progress_interval_s = 10;
  // run-cell
  fs::path cell_dir_arg;
  int cell = -1;
  std::string cell_list;
  RunCellOptions cell_opts;
};

namespace {

fs::path self_exe() { return fs::read_symlink("/proc/self/exe"); }

// CLI11's PositiveNumber and NonNegativeNumber print a 300-digit range, let nan through and
// clamp what does not fit the option's type; these say what is expected instead.
CLI::Validator integer_in(long long min, long long max) {
  return CLI::Validator(
      [min, max](std::string& text) -> std::string {
        const char* begin = text.data() + (text.rfind('+', 0) == 0 ? 1 : 0);
        const char* end = text.data() + text.size();
        long long v = 0;
        const auto [at, ec] = std::from_chars(begin, end, v);
        const std::string range = std::to_string(min) + " to " + std::to_string(max);
        if (ec == std::errc::result_out_of_range) return "must be an integer from " + range + ", not " + text;
        if (ec != std::errc() || at != end) return "expected an integer, not '" + text + "'";
        if (v < min) return "must be at least " + std::to_string(min) + ", not " + text;
        if (v > max) return "must be at most " + std::to_string(max) + ", not " + text;
        return "";
      },
      "INT>=" + std::to_string(min));
}

// Seconds: finite (nan would be stored as null in sweep.json, or poll forever), >= min, or > min
// when `strictly`; `allow_inf` for "no limit".
CLI::Validator seconds_at_least(double min, bool strictly, bool allow_inf = false) {
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size()) return "expected a number of seconds, not '" + text + "'";
        if (std::isnan(v) || (std::isinf(v) && !allow_inf)) return "must be a finite number of seconds, not " + text;
        char buf[32];
        std::snprintf(buf, sizeof buf, "%g", min);
        if (strictly ? !(v > min) : !(v >= min))
          return std::string("must be ") + (strictly ? "more than " : "at least ") + buf + " s, not " + text;
        return "";
      },
      strictly ? "SECONDS>0" : "SECONDS>=0");
}

std::string joined_command(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) s += (i ? " " : "") + std::string(argv[i]);
  return s;
}

// Grids up to this many points are validated point by point; larger ones one axis value at a
// time (each value of each axis with the other axes at their first value, plus the last point):
// a value that is invalid on its own is caught either way, a bad *combination* only point by point.
constexpr std::size_t kValidateEveryPointUpTo = 2000;

// Value indices of one axis to validate in a large grid: all of them, except on a numeric axis of
// more than kNumericAxisSamples values (a range()), where a parameter's range check is decided by
// the extremes: its smallest and largest value and evenly spaced ones between.
constexpr std::size_t kNumericAxisSamples = 16;
std::vector<std::size_t> values_to_validate(const Axis& axis) {
  const std::size_t n = axis.values.size();
  std::vector<double> numbers;
  for (const auto& v : axis.values) {
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    if (v.empty() || end != v.c_str() + v.size()) break;
    numbers.push_back(x);
  }
  std::vector<std::size_t> all(n);
  for (std::size_t i = 0; i < n; ++i) all[i] = i;
  if (numbers.size() != n || n <= kNumericAxisSamples) return all;
  std::set<std::size_t> picked;
  picked.insert(static_cast<std::size_t>(std::min_element(numbers.begin(), numbers.end()) - numbers.begin()));
  picked.insert(static_cast<std::size_t>(std::max_element(numbers.begin(), numbers.end()) - numbers.begin()));
  for (std::size_t k = 0; k < kNumericAxisSamples - 2; ++k) picked.insert(k * (n - 1) / (kNumericAxisSamples - 3));
  return {picked.begin(), picked.end()};
}

// The grid points to validate: indices into `cells` (trial 0 of each point; trials differ only in
// the seed).
std::vector<std::size_t> points_to_validate(const Grid& grid, const std::vector<Cell>& cells, bool every_point) {
  std::vector<std::size_t> points;
  for (std::size_t i = 0; i < cells.size(); ++i)
    if (cells[i].trial == 0) points.push_back(i);
  if (every_point || points.size() <= kValidateEveryPointUpTo) return points;
  // Cell index of a point from its per-axis value indices (mixed radix, last axis fastest).
  auto cell_of = [&](const std::vector<std::size_t>& at) {
    std::size_t p = 0;
    for (std::size_t a = 0; a < grid.axes.size(); ++a) p = p * grid.axes[a].values.size() + at[a];
    return p * static_cast<std::size_t>(grid.trials);
  };
  std::set<std::size_t> chosen{0, cells.size() - static_cast<std::size_t>(grid.trials)};
  for (std::size_t a = 0; a < grid.axes.size(); ++a) {
    std::vector<std::size_t> at(grid.axes.size(), 0);
    for (const std::size_t v : values_to_validate(grid.axes[a])) {
      at[a] = v;
      chosen.insert(cell_of(at));
    }
  }
  return {chosen.begin(), chosen.end()};
}

// The grid must resolve and validate before anything runs (see kValidateEveryPointUpTo).
bool validate_cells(const SweepSpec& spec, const std::vector<Cell>& cells, const fs::path& dir, bool every_point,
                    double progress_interval_s) {
  PluginRegistry registry;
  try {
    registry.load_search_path(PluginRegistry::search_path(spec.run.plugin_paths));
  } catch (const PluginError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return false;
  }
  const std::vector<std::size_t> points = points_to_validate(spec.grid, cells, every_point);
  const std::size_t grid_points = cells.size() / static_cast<std::size_t>(spec.grid.trials);
  if (points.size() < grid_points)
    std::cerr << "validating " << points.size() << " of the " << grid_points
              << " grid points: every value of every axis once (grids of more than " << kValidateEveryPointUpTo
              << " points; --validate-all checks every point)\n";
  int errors = 0;
  std::set<std::string> printed;  // a fixed override's error is the same in every cell: once
  auto last_report = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Cell& c = cells[points[k]];
    if (const auto now = std::chrono::steady_clock::now();
        std::chrono::duration<double>(now - last_report).count() >= progress_interval_s) {
      std::cerr << "validated " << k << " of " << points.size() << " grid points\n";
      last_report = now;
    }
    try {
      BuildOptions opts;
      opts.output_dir = cell_dir(dir, c.index);
      (void)build_graph(load_pipeline(spec.grid.pipeline, c.overrides(spec.grid)), spec.grid.pipeline, registry, opts);
    } catch (const ConfigError& e) {
      std::string what;
      for (std::size_t a = 0; a < spec.grid.axes.size(); ++a)
        what += (a ? " " : "") + spec.grid.axes[a].key + "=" + c.values[a];
      const std::string cell = "cell " + std::to_string(c.index) + (what.empty() ? "" : " (" + what + ")") + ": ";
      // The loader locates an override's error at "<command line> (argument k)", k counting the
      // cell's overrides: name where that override was written instead (sw.yaml:line, argument).
      const std::vector<Location> origins = c.origins(spec.grid);
      for (Diagnostic d : e.diagnostics()) {
        bool every_cell = false;
        if (d.where.file == "<command line>" && d.where.column >= 1 &&
            static_cast<std::size_t>(d.where.column) <= origins.size()) {
          const std::size_t k = static_cast<std::size_t>(d.where.column) - 1;
          if (!origins[k].file.empty()) d.where = origins[k];
          every_cell = k < spec.grid.fixed.size();
        }
        const std::string line = (every_cell ? "error: " : cell) + d.str();
        if (printed.insert(line).second) std::cerr << line << "\n";
      }
      if (++errors >= 5) break;
    } catch (const PluginError& e) {
      std::cerr << "error: " << e.what() << "\n";
      return false;
    }
  }
  if (errors) std::cerr << "the sweep is invalid; nothing was run\n";
  return errors == 0;
}

int cmd_sweep(const SweepCommands& o, int argc, char** argv) {
  if (o.status_dir) return sweep_status(*o.status_dir, o.wait_s);
  if (o.backend != "local" && o.backend != "slurm") {
    std::cerr << "error: --backend must be local or slurm\n";
    return 2;
  }
  // Each --slurm-arg becomes one "#SBATCH" line of a shell script: refused before anything is written.
  for (const auto& a : o.slurm_args)
    if (const std::string problem = sbatch_arg_problem(a); !problem.empty()) {
      std::cerr << "error: " << problem << "\n";
      return 2;
    }
  Grid grid;
  std::vector<std::string> overrides = o.args;
  int offset = 1;
  try {
    if (o.sweep_file) {
      grid = load_sweep_file(*o.sweep_file, o.max_cells);
    } else {
      if (overrides.empty()) {
        std::cerr << "error: give a pipeline (augplan sweep P.yaml -m key=a,b ...), --sweep FILE or --status DIR\n";
        return 2;
      }
      grid.pipeline = fs::absolute(overrides.front()).lexically_normal();
      std::error_code ec;
      const fs::file_status st = fs::status(grid.pipeline, ec);
      if (!fs::exists(st)) {
        std::cerr << "error: pipeline " << overrides.front() << " not found\n";
        return 2;
      }
      if (fs::is_directory(st)) {
        std::cerr << "error: pipeline " << overrides.front() << " is a directory, not a pipeline file\n";
        return 2;
      }
      overrides.erase(overrides.begin());
      offset = 2;
    }
    add_cli_arguments(grid, overrides, o.multirun || o.sweep_file.has_value(), offset, o.max_cells);
    if (o.trials) grid.trials = *o.trials;
    if (o.seed) {
      grid.seed = *o.seed;
      grid.seed_given = true;
    }
    resolve_seed(grid);
  } catch (const GridError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  if (o.out.empty()) {
    std::cerr << "error: --out DIR is required\n";
    return 2;
  }
  std::vector<Cell> cells;
  try {
    cells = expand(grid, o.max_cells);
  } catch (const GridError& e) {
    // The size of the whole sweep: the sweep file is what to change.
    std::cerr << "error: " << (o.sweep_file ? o.sweep_file->string() + ": " : "") << e.what() << "\n";
    return 2;
  }
  const fs::path dir = fs::absolute(o.out).lexically_normal();
  SweepSpec spec;
  spec.grid = grid;
  spec.cells = static_cast<int>(cells.size());
  spec.command = joined_command(argc, argv);
  spec.run.max_ticks = o.ticks;
  spec.run.threads = o.threads;
  spec.run.timeout_s = o.timeout_s;
  for (const auto& p : *o.plugin_paths) spec.run.plugin_paths.push_back(fs::absolute(p));

  // One sweep per folder at a time: the lock is held until this process exits (local runs)
  // or has submitted (Slurm), and a folder whose Slurm jobs still run is refused too.
  std::string holder;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    std::cerr << "error: --out " << o.out.string() << ": cannot create the sweep folder " << dir.string() << " ("
              << ec.message() << ")\n";
    return 2;
  }
  const std::optional<SweepLock> lock = SweepLock::acquire(dir, holder);
  if (!lock) {
    std::cerr << "error: " << dir.string() << " is locked by a running sweep (" << holder
              << "); wait for it (augplan sweep --status " << dir.string() << ") or stop it first\n";
    return 2;
  }
  std::string active;
  try {
    active = active_slurm_jobs(dir);
  } catch (const std::exception& e) {  // a job id in sweep.json that is not one
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  if (!active.empty()) {
    std::cerr << "error: " << dir.string() << " has Slurm jobs still queued or running: " << active
              << "; wait for them (augplan sweep --status " << dir.string() << ") or scancel them first\n";
    return 2;
  }
  if (fs::exists(dir / "sweep.json")) {
    SweepSpec old;
    try {
      old = read_sweep(dir);
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << "\n";
      return 2;
    }
    if (!same_cells(old, spec)) {
      std::cerr << "error: " << dir.string() << " holds a different sweep (" << old.command
                << "); resume it with the same pipeline, overrides, trials, seed and --ticks, or use another --out\n";
      return 2;
    }
  }
  if (!validate_cells(spec, cells, dir, o.validate_all, std::min(o.progress_interval_s, 2.0))) return 2;
  try {
    write_sweep(dir, spec, cells);  // same cells: rewriting keeps them, updates timeout/threads
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  if (o.backend == "slurm") {
    SlurmOptions so;
    so.array_limit = o.jobs;
    so.cells_per_task = o.cells_per_task;
    so.sbatch_args = o.slurm_args;
    so.dry_run = o.dry_run;
    so.retry_failed = !o.no_retry_failed;
    so.self_exe = self_exe();
    return submit_slurm(dir, spec, cells, so);
  }
  if (o.dry_run) {
    std::cout << "wrote " << (dir / "cells.jsonl").string() << " (" << cells.size() << " cells)\n";
    return 0;
  }
  LocalOptions lo;
  lo.jobs = o.jobs;
  lo.retry_failed = !o.no_retry_failed;
  lo.progress_interval_s = o.progress_interval_s;
  lo.cells_per_process = o.trials_per_process;
  lo.self_exe = self_exe();
  return run_local(dir, spec, cells, lo);
}

int cmd_collect(const SweepCommands& o) {
  const fs::path exe = self_exe().parent_path() / "augplan-collect";
  std::vector<std::string> args = o.collect->remaining();
  std::vector<char*> argv;
  std::string name = "augplan-collect";
  argv.push_back(name.data());
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  ::execv(exe.c_str(), argv.data());
  std::cerr << "error: cannot run " << exe.string() << " (" << std::strerror(errno)
            << "); it is built with the sweep tools (tools/sweep)\n";
  return 3;
}

}  // namespace

std::shared_ptr<SweepCommands> add_sweep_commands(CLI::App& app, std::vector<fs::path>& plugin_paths,
                                                  std::string& log_level) {
  auto c = std::make_shared<SweepCommands>();
  c->plugin_paths = &plugin_paths;
  c->log_level = &log_level;
  auto add_common = [&](CLI::App* sub) {
    sub->add_option("--plugin-path", plugin_paths, "folder or .so to search for plugins first (one per flag, repeatable)")
        ->allow_extra_args(false);
    sub->add_option("--log-level", log_level, "trace, debug, info, warn, error, off")
        ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}));
  };

  auto* s = app.add_subcommand("sweep", "run a pipeline over a parameter grid x trials (local pool or Slurm)");
  c->sweep = s;
  add_common(s);
  s->add_option("args", c->args,
                "pipeline YAML, then overrides; with -m, key=v1,v2,... sweeps key (commas inside [..], "
                "{..} or quotes do not split)");
  s->add_flag("-m,--multirun", c->multirun, "expand comma-separated values into a grid (Hydra's -m)");
  s->add_option("--sweep", c->sweep_file, "sweep YAML {pipeline, grid, trials, seed, overrides}")->check(CLI::ExistingFile);
  s->add_option("--trials", c->trials, "random trials per grid point (seeds base+0 .. base+N-1)")
      ->check(integer_in(1, std::numeric_limits<int>::max()));
  s->add_option("--seed", c->seed, "base seed (default: the pipeline's seed)")
      ->check(integer_in(0, std::numeric_limits<long long>::max()));
  s->add_option("--out", c->out, "sweep folder (cells.jsonl, sweep.json, one folder per cell)");
  s->add_option("--backend", c->backend, "local (process pool) or slurm (one job array)")
      ->check(CLI::IsMember({"local", "slurm"}));
  s->add_option("--jobs", c->jobs, "cells at once (local: default = cores; slurm: the array's %K limit)")
      ->check(integer_in(1, std::numeric_limits<int>::max()));
  s->add_option("--timeout", c->timeout_s, "per-cell wall-clock limit in s (the cell is killed and FAILED)")
      ->check(seconds_at_least(0, false));
  s->add_option("--ticks", c->ticks, "stop each run after this many ticks")
      ->check(integer_in(1, std::numeric_limits<long long>::max()));
  s->add_option("--threads", c->threads, "worker threads per cell (augplan run --threads)")->check(CLI::Range(1, 256));
  s->add_flag("--no-retry-failed", c->no_retry_failed, "on resume, leave FAILED cells as they are");
  s->add_option("--trials-per-process,--trials-per-cell", c->trials_per_process,
                "local: consecutive cells (trials) one worker process runs, sharing plugins, worlds, maps and "
                "network sessions (default 0: automatic, each batch 1/(2 jobs) of the cells not yet batched, at most 64, shrinking to 1 at the end)")
      ->check(integer_in(0, std::numeric_limits<int>::max()));
  s->add_option("--cells-per-task", c->cells_per_task, "slurm: cells run one after another by each array task")
      ->check(integer_in(1, std::numeric_limits<int>::max()));
  s->add_option("--slurm-arg", c->slurm_args,
                "slurm: extra #SBATCH line, e.g. --slurm-arg=--partition=gpu --slurm-arg=--time=00:30:00")
      ->allow_extra_args(false);
  s->add_flag("--validate-all", c->validate_all,
              "validate every grid point (default: every point of grids up to 2000 points, else every axis value once)");
  s->add_option("--max-cells", c->max_cells, "refuse sweeps of more cells than this (default 100000)")
      ->check(integer_in(1, std::numeric_limits<long long>::max()));
  s->add_flag("--dry-run", c->dry_run, "write cells.jsonl (and the sbatch script) without running anything");
  s->add_option("--status", c->status_dir, "report the progress of the sweep in this folder");
  s->add_option("--wait", c->wait_s, "with --status: poll until no cell is left to run, at most this many s (inf: no limit)")
      ->check(seconds_at_least(0, false, true));
  s->add_option("--progress-interval", c->progress_interval_s, "s between progress lines when stderr is not a terminal")
      ->check(seconds_at_least(0, true));

  auto* r = app.add_subcommand("run-cell", "run one cell of a sweep folder (used by the sweep backends)");
  c->run_cell = r;
  add_common(r);
  r->add_option("dir", c->cell_dir_arg, "sweep folder")->required();
  auto* one = r->add_option("--cell", c->cell, "cell index (cells.jsonl)")
      ->check(integer_in(0, std::numeric_limits<int>::max()));
  auto* many = r->add_option("--cells", c->cell_list, "cells A-B,C,... run in order by one worker process");
  one->excludes(many);
  many->excludes(one);
  r->add_flag("--force", c->cell_opts.force, "run even when the cell is DONE");
  r->add_flag("--skip-failed", c->cell_opts.skip_failed, "leave a FAILED cell as it is");
  r->add_flag("--quiet", c->cell_opts.quiet, "print nothing on success");

  auto* col = app.add_subcommand("collect", "tables and plots of a sweep folder (runs augplan-collect; --help there)");
  col->prefix_command();
  col->set_help_flag();
  c->collect = col;
  return c;
}

int run_sweep_commands(const SweepCommands& c, int argc, char** argv, bool& handled) {
  handled = true;
  if (c.sweep->parsed()) return cmd_sweep(c, argc, argv);
  if (c.run_cell->parsed()) {
    RunCellOptions opts = c.cell_opts;
    opts.log_level = *c.log_level;
    if (c.cell_list.empty()) {
      if (c.cell < 0) {
        std::cerr << "error: run-cell needs --cell I or --cells A-B,...\n";
        return 2;
      }
      return run_cell(c.cell_dir_arg, c.cell, opts);
    }
    return run_cell_list(c.cell_dir_arg, c.cell_list, opts);
  }
  if (c.collect->parsed()) return cmd_collect(c);
  handled = false;
  return 0;
}

}  // namespace augplan::sweep
