#include "sweep_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>

namespace augplan::sweep {

namespace {

std::string read_all(int fd) {
  std::string s;
  char buf[256];
  ::lseek(fd, 0, SEEK_SET);
  for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) > 0;) s.append(buf, static_cast<std::size_t>(n));
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

std::string self_description() {
  char host[256] = "unknown";
  ::gethostname(host, sizeof host - 1);
  char when[64] = "";
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  ::gmtime_r(&now, &tm);
  std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return "host " + std::string(host) + ", pid " + std::to_string(::getpid()) + ", since " + when;
}

}  // namespace

std::optional<SweepLock> SweepLock::acquire(const std::filesystem::path& dir, std::string& holder) {
  const std::filesystem::path file = dir / "sweep.lock";
  const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) {
    holder = "cannot open " + file.string() + ": " + std::strerror(errno);
    return std::nullopt;
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    holder = err == EWOULDBLOCK ? read_all(fd) : "flock " + file.string() + ": " + std::strerror(err);
    if (holder.empty()) holder = "another process (it has not written its name yet)";
    ::close(fd);
    return std::nullopt;
  }
  // Ours: replace the previous holder's description (rewritten in place, the file stays).
  const std::string me = self_description() + "\n";
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, me.data(), me.size(), 0) != static_cast<ssize_t>(me.size())) {
    holder = "cannot write " + file.string() + ": " + std::strerror(errno);
    ::close(fd);
    return std::nullopt;
  }
  return SweepLock(fd);
}

SweepLock::~SweepLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the flock
}

}  // namespace augplan::sweep
