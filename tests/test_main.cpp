// The Catch2 main of every C++ test binary. Each run gets its own scratch folder under the system
// temporary folder, exported as TMPDIR (which std::filesystem::temp_directory_path() and the
// child processes the tests start use), and removed when the run ends, so that tests that make
// files "in the temporary folder" leave nothing behind, however they name them.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

int main(int argc, char* argv[]) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path scratch = fs::temp_directory_path(ec) / ("augplan_tests_" + std::to_string(::getpid()));
  const bool own = !ec && fs::create_directories(scratch, ec) && !ec;
  const char* before = std::getenv("TMPDIR");
  const std::string previous = before ? before : "";
  if (own) ::setenv("TMPDIR", scratch.c_str(), 1);
  const int rc = Catch::Session().run(argc, argv);
  if (own) {
    // TMPDIR back first: destructors of statics run after main and may ask for the temp folder.
    if (before) ::setenv("TMPDIR", previous.c_str(), 1); else ::unsetenv("TMPDIR");
    fs::remove_all(scratch, ec);  // best effort: a failure to clean up is not a test failure
  }
  return rc;
}
