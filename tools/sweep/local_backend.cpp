#include "local_backend.hpp"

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
#include <map>
#include <sstream>
#include <thread>

#include "augplan/runtime/runner.hpp"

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

pid_t spawn_cell(const fs::path& exe, const fs::path& dir, int index) {
  const std::string dir_s = dir.string(), index_s = std::to_string(index), exe_s = exe.string();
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
  ::execl(exe_s.c_str(), "augplan", "run-cell", dir_s.c_str(), "--cell", index_s.c_str(), "--quiet",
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
  std::deque<int> todo;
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
  std::cerr << "sweep " << dir.string() << ": " << cells.size() << " cells, " << already_done << " already done";
  if (kept_failed) std::cerr << ", " << kept_failed << " failed earlier (not retried)";
  std::cerr << "; running " << todo.size() << " on " << jobs << (jobs == 1 ? " process" : " processes") << "\n";

  struct sigaction sa {}, old_int {}, old_term {};
  sa.sa_handler = on_interrupt;
  sigemptyset(&sa.sa_mask);
  g_interrupted = 0;
  ::sigaction(SIGINT, &sa, &old_int);
  ::sigaction(SIGTERM, &sa, &old_term);

  const bool tty = ::isatty(STDERR_FILENO);
  std::map<pid_t, int> running;  // pid -> cell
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
    o << "[" << finished << "/" << total << "] " << done << " done, " << failed << " failed, " << running.size()
      << " running, elapsed " << format_duration(elapsed) << ", ETA " << (remaining == 0 ? "0s" : format_duration(eta));
    if (tty)
      std::cerr << "\r\033[K" << o.str() << (final_line ? "\n" : "") << std::flush;
    else
      std::cerr << o.str() << "\n";
  };

  while ((!todo.empty() || !running.empty())) {
    while (!g_interrupted && !todo.empty() && static_cast<int>(running.size()) < jobs) {
      const int index = todo.front();
      todo.pop_front();
      const pid_t pid = spawn_cell(opt.self_exe, dir, index);
      if (pid < 0) {
        std::cerr << "error: fork failed: " << std::strerror(errno) << "\n";
        todo.push_front(index);
        break;
      }
      running[pid] = index;
    }
    if (g_interrupted) {
      for (const auto& [pid, index] : running) ::kill(pid, SIGTERM);  // supervisors stop their workers
      todo.clear();
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid > 0 && running.count(pid)) {
      const int index = running[pid];
      running.erase(pid);
      const CellState s = cell_state(dir, index);
      if (s == CellState::Done) {
        ++done;
      } else if (s == CellState::Failed) {
        ++failed;
      } else if (!g_interrupted) {  // the supervisor itself died without a record
        nlohmann::json rec = {{"index", index}, {"status", "failed"}};
        rec["reason"] = WIFSIGNALED(status) ? "run-cell killed by signal " + std::to_string(WTERMSIG(status))
                                            : "run-cell exited with " + describe_exit_code(WEXITSTATUS(status)) +
                                                  " without a record";
        write_file_atomically(cell_dir(dir, index) / "FAILED", rec.dump(2) + "\n");
        ++failed;
      }
      if (!tty && failed && s == CellState::Failed) std::cerr << "cell " << index << " failed\n";
    } else if (pid <= 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    const auto now = std::chrono::steady_clock::now();
    const double since = std::chrono::duration<double>(now - last_print).count();
    if ((tty && since >= 0.25) || (!tty && since >= opt.progress_interval_s)) {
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
