// augplan sweep — one running sweep per folder (as Snakemake locks its working directory): the
// process that runs or submits a sweep holds an exclusive flock(2) on DIR/sweep.lock, which
// names its host, pid and start time. flock is released by the kernel when the holder exits in
// any way (kill -9 included), so a crashed sweep never leaves a stale lock behind, and the file
// descriptor is close-on-exec so that cell processes do not inherit the lock.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace augplan::sweep {

class SweepLock {
 public:
  /// Takes the lock of `dir` (created if needed). On failure returns nullopt and sets `holder`
  /// to what the lock file says about its holder ("host H, pid P, since T"), or to the reason
  /// the lock file could not be opened.
  static std::optional<SweepLock> acquire(const std::filesystem::path& dir, std::string& holder);

  SweepLock(SweepLock&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
  SweepLock& operator=(SweepLock&&) = delete;
  SweepLock(const SweepLock&) = delete;
  ~SweepLock();

 private:
  explicit SweepLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

}  // namespace augplan::sweep
