#include "run_cell.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <iostream>
#include <thread>

#include "augplan/runtime/graph.hpp"
#include "augplan/runtime/pipeline_loader.hpp"
#include "augplan/runtime/plugin_registry.hpp"
#include "augplan/runtime/runner.hpp"
#include "sweep_dir.hpp"

namespace augplan::sweep {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

volatile sig_atomic_t g_stop_signal = 0;
void on_stop_signal(int sig) { g_stop_signal = sig; }

std::string iso_time_now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S%z", std::localtime(&t));
  return buf;
}

std::string host_name() {
  char buf[256] = {0};
  ::gethostname(buf, sizeof buf - 1);
  return buf;
}

void print_config_errors(const ConfigError& e) {
  for (const auto& d : e.diagnostics()) std::cerr << d.str() << "\n";
}

// The worker: everything `augplan run` does, with the cell's folder as output folder.
int work(const SweepSpec& spec, const Cell& cell, const fs::path& out) {
  std::cout << "cell " << cell.index << " (trial " << cell.trial << ", seed " << cell.seed << ")\naugplan run "
            << spec.grid.pipeline.string();
  const std::vector<std::string> overrides = cell.overrides(spec.grid);
  for (const auto& o : overrides) std::cout << " '" << o << "'";
  std::cout << std::endl;
  PluginRegistry registry;
  Graph graph;
  try {
    registry.load_search_path(PluginRegistry::search_path(spec.run.plugin_paths));
    const ConfigNode resolved = load_pipeline(spec.grid.pipeline, overrides);
    write_file_atomically(out / "resolved.yaml", to_yaml(resolved));
    BuildOptions opts;
    opts.output_dir = out;
    graph = build_graph(resolved, spec.grid.pipeline, registry, opts);
  } catch (const ConfigError& e) {
    print_config_errors(e);
    std::cerr << "error: invalid pipeline for this cell\n";
    return 2;
  } catch (const PluginError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 3;
  }
  RunOptions run_opts;
  run_opts.threads = spec.run.threads;
  if (spec.run.max_ticks) run_opts.max_ticks = *spec.run.max_ticks;
  RunResult result;
  try {
    result = run_graph(graph, run_opts);
  } catch (const ConfigError& e) {
    print_config_errors(e);
    std::cerr << "error: invalid pipeline for this cell\n";
    return 2;
  }
  write_file_atomically(out / "metrics.json", metrics_json(graph, result));
  write_file_atomically(out / "timing.json", timing_json(result));
  std::cout << "ran " << result.ticks << " ticks (" << result.sim_time << " s simulated) in " << result.wall_s
            << " s: " << (result.ok ? result.stop_reason : "FAILED") << "\n"
            << format_timing_table(result);
  if (!result.ok) {
    std::cerr << "error: " << result.error << "\n";
    return 1;
  }
  return 0;
}

// The last "error: ..." line of the log, for the FAILED record.
std::string last_error_line(const fs::path& log) {
  std::string text;
  try {
    text = read_text(log);
  } catch (const std::exception&) {
    return "";
  }
  std::string found;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(pos, end - pos);
    if (line.rfind("error: ", 0) == 0 || line.find(": error") != std::string::npos ||
        line.find("what():") != std::string::npos)
      found = line;
    pos = end + 1;
  }
  return found.size() > 2000 ? found.substr(0, 2000) : found;
}

// Removes what an earlier attempt left (Slurm's own output file stays: slurmstepd holds it open).
void clean_cell_dir(const fs::path& d) {
  for (const auto& e : fs::directory_iterator(d))
    if (e.path().filename() != "slurm.out") fs::remove_all(e.path());
}

}  // namespace

std::string describe_exit_code(int code) {
  switch (code) {
    case 1: return "exit code 1 (run failed)";
    case 2: return "exit code 2 (invalid pipeline)";
    case 3: return "exit code 3 (plugin could not be loaded)";
    case 127: return "exit code 127 (could not start)";
    default: return "exit code " + std::to_string(code);
  }
}

int run_cell(const fs::path& dir_in, int index, const RunCellOptions& options) {
  const fs::path dir = fs::absolute(dir_in);
  const auto folder = read_sweep_folder_or_report(dir);
  if (!folder) return 2;
  const SweepSpec& spec = folder->spec;
  const std::vector<Cell>& cells = folder->cells;
  if (index < 0 || index >= static_cast<int>(cells.size())) {
    std::cerr << "error: --cell " << index << ": the sweep in " << dir.string() << " has cells 0.."
              << cells.size() - 1 << "\n";
    return 2;
  }
  const Cell& cell = cells[static_cast<std::size_t>(index)];
  const fs::path out = cell_dir(dir, index);
  const CellState before = cell_state(dir, index);
  if (before == CellState::Done && !options.force) {
    if (!options.quiet) std::cout << "cell " << index << ": already done\n";
    return 0;
  }
  if (before == CellState::Failed && options.skip_failed) {
    if (!options.quiet) std::cout << "cell " << index << ": failed earlier, skipped\n";
    return 0;
  }
  fs::create_directories(out);
  clean_cell_dir(out);
  const fs::path log_part = out / "log.txt.part";
  const int log_fd = ::open(log_part.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log_fd < 0) {
    std::cerr << "error: cannot write " << log_part.string() << ": " << std::strerror(errno) << "\n";
    return 2;
  }

  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGTERM, SIGINT, SIGHUP}) ::sigaction(sig, &sa, nullptr);

  const std::string started = iso_time_now();
  const auto t0 = std::chrono::steady_clock::now();
  std::cout.flush();
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    std::cerr << "error: fork failed: " << std::strerror(errno) << "\n";
    return 2;
  }
  if (pid == 0) {
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // never outlive the supervisor
    if (::getppid() != parent) ::_exit(128 + SIGKILL);
    for (int sig : {SIGTERM, SIGINT, SIGHUP}) ::signal(sig, SIG_DFL);
    ::dup2(log_fd, STDOUT_FILENO);
    ::dup2(log_fd, STDERR_FILENO);
    ::close(log_fd);
    spdlog::set_level(spdlog::level::from_str(options.log_level));
    int rc = 1;
    try {
      rc = work(spec, cell, out);
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << "\n";
      rc = 1;
    }
    std::cout.flush();
    std::cerr.flush();
    spdlog::default_logger()->flush();
    std::fflush(nullptr);
    ::_exit(rc);  // no static destructors: plugins stay loaded until the process is gone
  }
  ::setpgid(pid, pid);  // also here, so that a kill right after fork reaches the group
  ::close(log_fd);
  append_event(dir, std::to_string(std::time(nullptr)) + " start " + std::to_string(index) + " " + host_name() +
                        " " + std::to_string(pid));

  int status = 0;
  bool timed_out = false;
  int stopped_by = 0;
  auto wait_until_gone = [&](double grace_s) {
    const auto t = std::chrono::steady_clock::now();
    while (::waitpid(pid, &status, WNOHANG) == 0) {
      if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count() > grace_s) {
        ::kill(-pid, SIGKILL);
        ::waitpid(pid, &status, 0);
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  };
  for (int sleep_ms = 2;; sleep_ms = std::min(sleep_ms * 2, 50)) {
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid) break;
    if (r < 0 && errno != EINTR) break;
    if (g_stop_signal) {
      stopped_by = g_stop_signal;
      ::kill(-pid, SIGTERM);
      wait_until_gone(1.0);
      break;
    }
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (spec.run.timeout_s > 0 && elapsed > spec.run.timeout_s) {
      timed_out = true;
      ::kill(-pid, SIGTERM);
      wait_until_gone(1.0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(sleep_ms));
  }
  ::kill(-pid, SIGKILL);  // anything the worker started in its group goes too
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::error_code ec;
  fs::rename(log_part, out / "log.txt", ec);
  const std::string now = std::to_string(std::time(nullptr));

  if (stopped_by) {  // interrupted: not the cell's fault, so it stays pending
    append_event(dir, now + " interrupted " + std::to_string(index) + " signal " + std::to_string(stopped_by));
    if (!options.quiet) std::cout << "cell " << index << ": interrupted (" << strsignal(stopped_by) << ")\n";
    return 128 + stopped_by;
  }
  json rec = {{"index", index}, {"trial", cell.trial}, {"seed", cell.seed}, {"started", started},
              {"finished", iso_time_now()}, {"wall_s", wall}, {"host", host_name()}};
  const bool ok = !timed_out && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (ok) {
    rec["status"] = "done";
    rec["exit_code"] = 0;
    write_file_atomically(out / "DONE", rec.dump(2) + "\n");
    append_event(dir, now + " done " + std::to_string(index) + " " + std::to_string(wall));
    if (!options.quiet) std::cout << "cell " << index << ": done in " << wall << " s\n";
    return 0;
  }
  std::string reason;
  if (timed_out) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3g", spec.run.timeout_s);
    reason = std::string("timeout: killed after ") + buf + " s";
  } else if (WIFSIGNALED(status)) {
    rec["signal"] = WTERMSIG(status);
    reason = "signal " + std::to_string(WTERMSIG(status)) + " (" + strsignal(WTERMSIG(status)) + ")";
  } else {
    rec["exit_code"] = WEXITSTATUS(status);
    reason = describe_exit_code(WEXITSTATUS(status));
  }
  rec["status"] = "failed";
  rec["reason"] = reason;
  const std::string error = last_error_line(out / "log.txt");
  if (!error.empty()) rec["error"] = error;
  write_file_atomically(out / "FAILED", rec.dump(2) + "\n");
  append_event(dir, now + " failed " + std::to_string(index) + " " + reason);
  if (!options.quiet) std::cout << "cell " << index << ": FAILED (" << reason << ")\n";
  return 1;
}

}  // namespace augplan::sweep
