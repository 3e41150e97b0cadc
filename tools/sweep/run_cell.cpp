#include "run_cell.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <deque>
#include <optional>
#include <sstream>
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

// The worker's part for one cell: everything `augplan run` does, with the cell's folder as output
// folder and the plugins (and the process's ResourceCache) shared with the cells before it.
int work(const PluginRegistry& registry, const SweepSpec& spec, const Cell& cell, const fs::path& out) {
  std::cout << "cell " << cell.index << " (trial " << cell.trial << ", seed " << cell.seed << ")\naugplan run "
            << spec.grid.pipeline.string();
  const std::vector<std::string> overrides = cell.overrides(spec.grid);
  for (const auto& o : overrides) std::cout << " '" << o << "'";
  std::cout << std::endl;
  Graph graph;
  // sweep.json names the pipeline by path; say so when it moved since (not just "invalid pipeline").
  std::error_code ec;
  if (!fs::is_regular_file(spec.grid.pipeline, ec)) {
    std::cerr << "error: the sweep's pipeline " << spec.grid.pipeline.string()
              << " is not found (moved or deleted since the sweep was written)\n";
    return 2;
  }
  try {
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

namespace {

// Worker -> supervisor messages, one line each: "S <index>" when a cell starts (its log is open),
// "E <index> <exit code>" when it ended (its files are written).
void send(int fd, const std::string& line) {
  const std::string l = line + "\n";
  for (std::size_t off = 0; off < l.size();) {
    const ssize_t n = ::write(fd, l.data() + off, l.size() - off);
    if (n <= 0) {
      if (n < 0 && errno == EINTR) continue;
      return;
    }
    off += static_cast<std::size_t>(n);
  }
}

// The worker process: runs `todo` in order, each cell with its log as stdout/stderr.
[[noreturn]] void worker_main(const SweepSpec& spec, const std::vector<Cell>& cells, const std::vector<int>& todo,
                              const fs::path& dir, int report_fd, const RunCellOptions& options) {
  spdlog::set_level(spdlog::level::from_str(options.log_level));
  PluginRegistry registry;
  std::optional<std::string> plugin_error;
  try {
    registry.load_search_path(PluginRegistry::search_path(spec.run.plugin_paths));
  } catch (const PluginError& e) {
    plugin_error = e.what();
  }
  for (const int index : todo) {
    const fs::path out = cell_dir(dir, index);
    std::error_code ec;
    fs::create_directories(out, ec);
    clean_cell_dir(out);
    const fs::path log_part = out / "log.txt.part";
    const int log_fd = ::open(log_part.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (log_fd < 0) ::_exit(2);
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    ::dup2(log_fd, STDOUT_FILENO);
    ::dup2(log_fd, STDERR_FILENO);
    ::close(log_fd);
    send(report_fd, "S " + std::to_string(index));
    int rc = 3;
    if (plugin_error) {
      std::cerr << "error: " << *plugin_error << "\n";
    } else {
      try {
        rc = work(registry, spec, cells[static_cast<std::size_t>(index)], out);
      } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        rc = 1;
      }
    }
    std::cout.flush();
    std::cerr.flush();
    spdlog::default_logger()->flush();
    std::fflush(nullptr);
    send(report_fd, "E " + std::to_string(index) + " " + std::to_string(rc));
  }
  ::_exit(0);  // no static destructors: plugins stay loaded until the process is gone
}

}  // namespace

namespace {

int run_folder_cells(const fs::path& dir, const SweepFolder& folder, const std::vector<int>& indices,
                     const RunCellOptions& options);

}  // namespace

int run_cells(const fs::path& dir_in, const std::vector<int>& indices, const RunCellOptions& options) {
  const fs::path dir = fs::absolute(dir_in);
  const auto folder = read_sweep_folder_or_report(dir);
  if (!folder) return 2;
  return run_folder_cells(dir, *folder, indices, options);
}

int run_cell_list(const fs::path& dir_in, const std::string& text, const RunCellOptions& options) {
  const fs::path dir = fs::absolute(dir_in);
  const auto folder = read_sweep_folder_or_report(dir);
  if (!folder) return 2;
  std::vector<int> indices;
  try {
    indices = parse_cell_list(text, static_cast<int>(folder->cells.size()));
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: --cells " << e.what() << " (" << dir.string() << " has cells 0.."
              << static_cast<long long>(folder->cells.size()) - 1 << ")\n";
    return 2;
  }
  return run_folder_cells(dir, *folder, indices, options);
}

namespace {

int run_folder_cells(const fs::path& dir, const SweepFolder& folder, const std::vector<int>& indices,
                     const RunCellOptions& options) {
  const SweepSpec& spec = folder.spec;
  const std::vector<Cell>& cells = folder.cells;
  std::deque<int> todo;
  for (const int index : indices) {
    if (index < 0 || index >= static_cast<int>(cells.size())) {
      std::cerr << "error: cell " << index << ": the sweep in " << dir.string() << " has cells 0.." << cells.size() - 1
                << "\n";
      return 2;
    }
    const CellState before = cell_state(dir, index);
    if (before == CellState::Done && !options.force) {
      if (!options.quiet) std::cout << "cell " << index << ": already done\n";
      continue;
    }
    if (before == CellState::Failed && options.skip_failed) {
      if (!options.quiet) std::cout << "cell " << index << ": failed earlier, skipped\n";
      continue;
    }
    todo.push_back(index);
  }

  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGTERM, SIGINT, SIGHUP}) ::sigaction(sig, &sa, nullptr);

  int failures = 0;
  // Writes a cell's DONE or FAILED record (and renames its log): `ok`, else `reason`.
  auto finalize = [&](int index, double wall, const std::string& started, bool ok, const json& extra,
                      const std::string& reason) {
    const fs::path out = cell_dir(dir, index);
    std::error_code ec;
    fs::rename(out / "log.txt.part", out / "log.txt", ec);
    const Cell& cell = cells[static_cast<std::size_t>(index)];
    json rec = {{"index", index}, {"trial", cell.trial}, {"seed", cell.seed}, {"started", started},
                {"finished", iso_time_now()}, {"wall_s", wall}, {"host", host_name()}};
    for (const auto& [k, v] : extra.items()) rec[k] = v;
    const std::string now = std::to_string(std::time(nullptr));
    if (ok) {
      rec["status"] = "done";
      rec["exit_code"] = 0;
      write_file_atomically(out / "DONE", rec.dump(2) + "\n");
      append_event(dir, now + " done " + std::to_string(index) + " " + std::to_string(wall));
      if (!options.quiet) std::cout << "cell " << index << ": done in " << wall << " s\n";
      return;
    }
    ++failures;
    rec["status"] = "failed";
    rec["reason"] = reason;
    const std::string error = last_error_line(out / "log.txt");
    if (!error.empty()) rec["error"] = error;
    write_file_atomically(out / "FAILED", rec.dump(2) + "\n");
    append_event(dir, now + " failed " + std::to_string(index) + " " + reason);
    if (!options.quiet)
      std::cout << "cell " << index << ": FAILED (" << reason << ")" << (error.empty() ? "" : ": " + error) << "\n";
  };

  // One worker runs the remaining cells in order; when it dies (crash, timeout kill) the cell it
  // was running is recorded FAILED and a fresh worker takes the rest.
  while (!todo.empty()) {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) {
      std::cerr << "error: pipe failed: " << std::strerror(errno) << "\n";
      return 2;
    }
    const std::vector<int> batch(todo.begin(), todo.end());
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
      ::close(fds[0]);
      worker_main(spec, cells, batch, dir, fds[1], options);
    }
    ::setpgid(pid, pid);  // also here, so that a kill right after fork reaches the group
    ::close(fds[1]);
    ::fcntl(fds[0], F_SETFL, O_NONBLOCK);

    std::optional<int> current;  // the cell the worker is running
    std::string started;
    auto t_cell = std::chrono::steady_clock::now();
    std::string buffer;
    int status = 0;
    bool worker_gone = false, timed_out = false;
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
    auto read_messages = [&] {
      char buf[512];
      for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;) buffer.append(buf, static_cast<std::size_t>(n));
      for (std::size_t nl; (nl = buffer.find('\n')) != std::string::npos;) {
        std::istringstream line(buffer.substr(0, nl));
        buffer.erase(0, nl + 1);
        char kind = 0;
        int index = -1, rc = 0;
        line >> kind >> index;
        if (kind == 'S') {
          current = index;
          started = iso_time_now();
          t_cell = std::chrono::steady_clock::now();
          append_event(dir, std::to_string(std::time(nullptr)) + " start " + std::to_string(index) + " " + host_name() +
                                " " + std::to_string(pid));
        } else if (kind == 'E' && line >> rc) {
          const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_cell).count();
          finalize(index, wall, started, rc == 0, json{{"exit_code", rc}}, describe_exit_code(rc));
          if (!todo.empty() && todo.front() == index) todo.pop_front();
          current.reset();
        }
      }
    };
    for (int sleep_ms = 2;; sleep_ms = std::min(sleep_ms * 2, 50)) {
      read_messages();
      const pid_t r = ::waitpid(pid, &status, WNOHANG);
      if (r == pid || (r < 0 && errno != EINTR)) {
        worker_gone = true;
        break;
      }
      if (g_stop_signal) {
        stopped_by = g_stop_signal;
        ::kill(-pid, SIGTERM);
        wait_until_gone(1.0);
        break;
      }
      if (current && spec.run.timeout_s > 0 &&
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t_cell).count() > spec.run.timeout_s) {
        timed_out = true;
        ::kill(-pid, SIGTERM);
        wait_until_gone(1.0);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(current ? sleep_ms : 2));
      if (!current) sleep_ms = 2;
    }
    ::kill(-pid, SIGKILL);  // anything the worker started in its group goes too
    read_messages();        // what it said before it went
    ::close(fds[0]);
    if (stopped_by) {  // interrupted: not the cells' fault, so they stay pending
      if (current)
        append_event(dir, std::to_string(std::time(nullptr)) + " interrupted " + std::to_string(*current) + " signal " +
                              std::to_string(stopped_by));
      if (!options.quiet) std::cout << "interrupted (" << strsignal(stopped_by) << ")\n";
      return 128 + stopped_by;
    }
    if (todo.empty()) break;
    // The worker ended with cells left: the one it was running (or, when it died before it
    // started any, the next one) failed; a fresh worker takes the rest.
    const int index = current.value_or(todo.front());
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_cell).count();
    json extra = json::object();
    std::string reason;
    if (timed_out) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.3g", spec.run.timeout_s);
      reason = std::string("timeout: killed after ") + buf + " s";
    } else if (worker_gone && WIFSIGNALED(status)) {
      extra["signal"] = WTERMSIG(status);
      reason = "signal " + std::to_string(WTERMSIG(status)) + " (" + strsignal(WTERMSIG(status)) + ")";
    } else {
      const int code = worker_gone && WIFEXITED(status) ? WEXITSTATUS(status) : 1;
      extra["exit_code"] = code;
      reason = code == 0 ? "worker ended without finishing the cell" : describe_exit_code(code);
    }
    if (!current) started = iso_time_now();
    finalize(index, wall, started, false, extra, reason);
    todo.erase(std::find(todo.begin(), todo.end(), index));
  }
  return failures ? 1 : 0;
}

}  // namespace

int run_cell(const fs::path& dir, int index, const RunCellOptions& options) {
  return run_cells(dir, {index}, options);
}

}  // namespace augplan::sweep

namespace augplan::sweep {

std::vector<int> parse_cell_list(const std::string& text, int cell_count) {
  std::vector<int> out;
  std::vector<bool> listed(static_cast<std::size_t>(std::max(cell_count, 0)), false);
  std::stringstream ss(text);
  std::string part;
  auto number = [&](const std::string& s) {
    std::size_t used = 0;
    int v = -1;
    try {
      v = std::stoi(s, &used);
    } catch (const std::logic_error&) {
      used = 0;
    }
    if (s.empty() || used != s.size() || v < 0)
      throw std::invalid_argument("'" + part + "' in '" + text + "': expected I or A-B (cell indices)");
    return v;
  };
  // Bounds before expanding: "0-2000000000" must not list 2e9 indices first.
  auto check = [&](int i) {
    if (i >= cell_count)
      throw std::invalid_argument("'" + part + "' in '" + text + "': cell " + std::to_string(i) + " does not exist");
  };
  auto add = [&](int i) {
    check(i);
    if (!listed[static_cast<std::size_t>(i)]) out.push_back(i);
    listed[static_cast<std::size_t>(i)] = true;
  };
  while (std::getline(ss, part, ',')) {
    const auto dash = part.find('-');
    if (dash == std::string::npos) {
      add(number(part));
      continue;
    }
    const int a = number(part.substr(0, dash)), b = number(part.substr(dash + 1));
    if (b < a) throw std::invalid_argument("'" + part + "' in '" + text + "': the range ends before it starts");
    check(b);
    for (int i = a; i <= b; ++i) add(i);
  }
  if (out.empty()) throw std::invalid_argument("'" + text + "': no cells");
  return out;
}

}  // namespace augplan::sweep
