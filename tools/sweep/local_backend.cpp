#include "local_backend.hpp"

#include "batches.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <deque>
#include <iostream>
#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "augplan/runtime/runner.hpp"
#include "slurm_backend.hpp"

namespace augplan::sweep {
namespace fs = std::filesystem;

namespace {

volatile sig_atomic_t g_interrupted = 0;
void on_interrupt(int sig) { g_interrupted = sig; }

std::string format_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const long long t = std::llround(s);
  char buf[32];
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%lldh%02lldm", t / 3600, (t % 3600) / 60);
  else if (t >= 60)
    std::snprintf(buf, sizeof buf, "%lldm%02llds", t / 60, t % 60);
  else
    std::snprintf(buf, sizeof buf, "%llds", t);
  return buf;
}

pid_t spawn_cells(const fs::path& exe, const fs::path& dir, const std::vector<int>& batch) {
  const std::string list = array_ranges(batch);  // "3-9,12", as run-cell --cells reads it
  const std::string dir_s = dir.string(), exe_s = exe.string();
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  // Child: its own process group (Ctrl-C reaches the sweep, which stops the cells in order),
  // and SIGTERM when the sweep dies, even by kill -9, so no cell outlives it.
  ::setpgid(0, 0);
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (::getppid() != parent) ::_exit(127);
  for (int sig : {SIGTERM, SIGINT, SIGHUP}) ::signal(sig, SIG_DFL);
  const int null_fd = ::open("/dev/null", O_RDWR);
  if (null_fd >= 0) {
    ::dup2(null_fd, STDIN_FILENO);
    ::dup2(null_fd, STDOUT_FILENO);
    ::close(null_fd);
  }
  ::execl(exe_s.c_str(), "augplan", "run-cell", dir_s.c_str(), "--cells", list.c_str(), "--quiet",
          static_cast<char*>(nullptr));
  std::fprintf(stderr, "error: cannot run %s: %s\n", exe_s.c_str(), std::strerror(errno));
  ::_exit(127);
}

}  // namespace

std::string failure_summary(const fs::path& dir, const std::vector<Cell>& cells, int max_listed) {
  std::map<CellState, int> n;
  std::vector<int> failed;
  for (const auto& c : cells) {
    const CellState s = cell_state(dir, c.index);
    ++n[s];
    if (s == CellState::Failed) failed.push_back(c.index);
  }
  std::ostringstream o;
  o << cells.size() << " cells: " << n[CellState::Done] << " done, " << n[CellState::Failed] << " failed";
  if (n[CellState::Running]) o << ", " << n[CellState::Running] << " running or interrupted";
  if (n[CellState::Pending]) o << ", " << n[CellState::Pending] << " pending";
  o << "\n";
  for (std::size_t i = 0; i < failed.size() && static_cast<int>(i) < max_listed; ++i) {
    const auto rec = cell_record(dir, failed[i]);
    o << "  cell " << failed[i] << ": " << rec.value("reason", std::string("failed"));
    if (rec.contains("error")) o << ": " << rec["error"].get<std::string>();
    o << "  (log: " << (cell_dir(dir, failed[i]) / "log.txt").string() << ")\n";
  }
  if (static_cast<int>(failed.size()) > max_listed)
    o << "  ... and " << failed.size() - static_cast<std::size_t>(max_listed) << " more failed cells\n";
  return o.str();
}

int run_local(const fs::path& dir, const SweepSpec& /*spec*/, const std::vector<Cell>& cells, const LocalOptions& opt) {
  const int jobs = opt.jobs > 0 ? opt.jobs : std::max(1u, std::thread::hardware_concurrency());
  std::vector<int> todo;
  int already_done = 0, kept_failed = 0;
  for (const auto& c : cells) {
    const CellState s = cell_state(dir, c.index);
    if (s == CellState::Done)
      ++already_done;
    else if (s == CellState::Failed && !opt.retry_failed)
      ++kept_failed;
    else
      todo.push_back(c.index);
  }
  // Batches of consecutive cells (trials of one grid point are consecutive), each run by one
  // worker process, shrinking towards the end (batches.hpp).
  std::deque<std::vector<int>> batches;
  std::size_t per = 0;
  for (auto& b : plan_batches(todo, jobs, opt.cells_per_process)) {
    per = std::max(per, b.size());
    batches.push_back(std::move(b));
  }
  std::cerr << "sweep " << dir.string() << ": " << cells.size() << " cells, " << already_done << " already done";
  if (kept_failed) std::cerr << ", " << kept_failed << " failed earlier (not retried)";
  std::cerr << "; running " << todo.size() << " on " << jobs << (jobs == 1 ? " process" : " processes");
  if (per > 1) std::cerr << ", up to " << per << " consecutive cells per worker";
  std::cerr << "\n";

  struct sigaction sa {}, old_int {}, old_term {};
  sa.sa_handler = on_interrupt;
  sigemptyset(&sa.sa_mask);
  g_interrupted = 0;
  ::sigaction(SIGINT, &sa, &old_int);
  ::sigaction(SIGTERM, &sa, &old_term);

  const bool tty = ::isatty(STDERR_FILENO);
  std::map<pid_t, std::vector<int>> running;  // pid -> its cells
  int done = 0, failed = 0;
  const std::size_t total = todo.size();
  const auto t0 = std::chrono::steady_clock::now();
  auto last_print = t0;
  auto progress = [&](bool final_line) {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const int finished = done + failed;
    const double remaining = static_cast<double>(total - static_cast<std::size_t>(finished));
    const double eta = finished > 0 ? elapsed / finished * remaining : NAN;
    std::ostringstream o;
    o << "[" << finished << "/" << total << "] " << done << " done, " << failed << " failed, "
      << std::min(running.size(), total - static_cast<std::size_t>(finished)) << " running, elapsed " << format_duration(elapsed) << ", ETA " << (remaining == 0 ? "0s" : format_duration(eta));
    if (tty)
      std::cerr << "\r\033[K" << o.str() << (final_line ? "\n" : "") << std::flush;
    else
      std::cerr << o.str() << "\n";
  };

  // Cells of running batches already finished (counted once, while the batch still runs).
  std::set<int> counted;
  auto count_finished = [&](const std::vector<int>& batch) {
    for (const int index : batch) {
      if (counted.count(index)) continue;
      const CellState s = cell_state(dir, index);
      if (s == CellState::Done) ++done;
      else if (s == CellState::Failed) ++failed;
      else continue;
      counted.insert(index);
      if (!tty && s == CellState::Failed) std::cerr << "cell " << index << " failed\n";
    }
  };
  while (!batches.empty() || !running.empty()) {
    while (!g_interrupted && !batches.empty() && static_cast<int>(running.size()) < jobs) {
      std::vector<int> batch = std::move(batches.front());
      batches.pop_front();
      const pid_t pid = spawn_cells(opt.self_exe, dir, batch);
      if (pid < 0) {
        std::cerr << "error: fork failed: " << std::strerror(errno) << "\n";
        batches.push_front(std::move(batch));
        break;
      }
      running[pid] = std::move(batch);
    }
    if (g_interrupted) {
      for (const auto& [pid, batch] : running) ::kill(pid, SIGTERM);  // supervisors stop their workers
      batches.clear();
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid > 0 && running.count(pid)) {
      const std::vector<int> batch = running[pid];
      running.erase(pid);
      if (!g_interrupted) {
        // A supervisor that died without a record: the cell it was running (log.txt.part) is
        // FAILED; the ones it had not started go back into the queue.
        std::vector<int> again;
        for (const int index : batch) {
          const CellState s = cell_state(dir, index);
          if (s == CellState::Running) {
            nlohmann::json rec = {{"index", index}, {"status", "failed"}};
            rec["reason"] = WIFSIGNALED(status) ? "run-cell killed by signal " + std::to_string(WTERMSIG(status))
                                                : "run-cell exited with " + describe_exit_code(WEXITSTATUS(status)) +
                                                      " without a record";
            write_file_atomically(cell_dir(dir, index) / "FAILED", rec.dump(2) + "\n");
          } else if (s == CellState::Pending) {
            again.push_back(index);
          }
        }
        if (!again.empty() && again.size() < batch.size()) batches.push_back(std::move(again));
        else if (!again.empty()) {  // nothing of the batch ran: it cannot start; record why
          for (const int index : again) {
            nlohmann::json rec = {{"index", index}, {"status", "failed"},
                                  {"reason", "run-cell exited with " + describe_exit_code(WEXITSTATUS(status)) +
                                                 " before running the cell"}};
            write_file_atomically(cell_dir(dir, index) / "FAILED", rec.dump(2) + "\n");
          }
        }
      }
      count_finished(batch);
    } else if (pid <= 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    const auto now = std::chrono::steady_clock::now();
    const double since = std::chrono::duration<double>(now - last_print).count();
    if ((tty && since >= 0.25) || (!tty && since >= opt.progress_interval_s)) {
      for (const auto& [p, batch] : running) count_finished(batch);
      progress(false);
      last_print = now;
    }
  }
  progress(true);
  ::sigaction(SIGINT, &old_int, nullptr);
  ::sigaction(SIGTERM, &old_term, nullptr);

  std::cerr << "sweep " << dir.string() << ": " << failure_summary(dir, cells);
  if (g_interrupted) {
    std::cerr << "interrupted: rerun the same command to resume (done cells are kept)\n";
    return 130;
  }
  for (const auto& c : cells)
    if (cell_state(dir, c.index) != CellState::Done) {
      std::cerr << "some cells failed: rerun the same command to retry them (--no-retry-failed keeps them)\n";
      return 1;
    }
  return 0;
}

}  // namespace augplan::sweep
