// Shared by the fuzz harnesses: a per-process scratch folder for readers that take paths, and
// the rule for what a harness may swallow. Every reader reports bad input by throwing an
// exception derived from std::exception (ConfigError, InputError, LayoutError, MeshError,
// DatasetError, ...); that is the expected outcome. Anything else - a crash, a sanitizer report,
// a hang, std::bad_alloc (an allocation the input should not have caused) - is a finding.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <new>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>

namespace augplan::fuzz {

/// The per-process scratch folder; removed when the process exits (a static's destructor), so
/// replays in the test run leave nothing in the temporary folder.
class ScratchDir {
 public:
  ScratchDir() : path_(std::filesystem::temp_directory_path() / ("augplan_fuzz_" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);  // best effort
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline const std::filesystem::path& scratch_dir() {
  static const ScratchDir dir;
  return dir.path();
}

/// Writes `bytes` to scratch_dir()/name and returns the path.
inline std::filesystem::path write_file(const std::string& name, std::string_view bytes) {
  const auto p = scratch_dir() / name;
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return p;
}

/// Runs `f`; an exception derived from std::exception is the reader refusing the input.
template <class F>
void expect_errors(F&& f) {
  try {
    f();
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception&) {
  }
}

/// The first byte picks a variant of the input (a format or a reader); the rest is the content.
struct Split {
  std::uint8_t selector = 0;
  std::string_view rest;
};
inline Split split(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return {};
  return {data[0], std::string_view(reinterpret_cast<const char*>(data) + 1, size - 1)};
}

}  // namespace augplan::fuzz
