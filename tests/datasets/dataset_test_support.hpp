// Helpers shared by the dataset and viz tests: shared-data location, temporary folders,
// parameter sets built from a StageSpec's defaults, and in-process pipeline runs.
#pragma once

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <unistd.h>

#include "augplan/params.hpp"
#include "augplan/runtime/graph.hpp"
#include "augplan/runtime/pipeline_loader.hpp"
#include "augplan/runtime/plugin_registry.hpp"
#include "augplan/runtime/runner.hpp"
#include "augplan/stage.hpp"

namespace augplan::test {

namespace fs = std::filesystem;

inline fs::path shared_data() { return fs::path(AUGPLAN_SHARED_DATA).lexically_normal(); }

/// Skips the calling test case (with a visible warning) when ../shared/data is absent.
#define AUGPLAN_REQUIRE_SHARED_DATA()                                                          \
  do {                                                                                         \
    if (!std::filesystem::exists(::augplan::test::shared_data())) {                            \
      WARN("skipped: shared data folder " << ::augplan::test::shared_data() << " is absent"); \
      return;                                                                                  \
    }                                                                                          \
  } while (0)

/// A fresh, empty folder removed when the object goes out of scope.
class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    path_ = fs::temp_directory_path() / ("augplan_" + tag + "_" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& s) const { return path_ / s; }

 private:
  fs::path path_;
};

inline void write_text(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream out(p, std::ios::binary);
  out << text;
}

/// Params with every default of `spec`, then `values` on top (no schema checks).
inline Params params_for(const StageSpec& spec, const std::map<std::string, ParamValue>& values) {
  std::map<std::string, ParamValue, std::less<>> all;
  for (const auto& ps : spec.params)
    if (ps.default_value) all[ps.name] = *ps.default_value;
  for (const auto& [k, v] : values) all[k] = v;
  return Params(std::move(all));
}

/// Runs the stage's check hook; returns the ParamError's "key: message", or "" when it passes.
inline std::string check_error(const StageSpec& spec, const Params& p) {
  PortTypes types;
  try {
    spec.check(p, types);
  } catch (const ParamError& e) {
    return e.key() + ": " + e.what();
  }
  return "";
}

/// Loads the named plugins of this build.
inline void load_plugins(PluginRegistry& reg, const std::vector<std::string>& names) {
  for (const auto& n : names)
    reg.load_library(fs::path(AUGPLAN_BINARY_DIR) / "lib" / "augplan" / "plugins" / ("libaugplan_" + n + ".so"));
}

/// Writes `yaml` to dir/pipeline.yaml, builds and runs it with outputs below dir/out.
inline RunResult run_yaml(const PluginRegistry& reg, const fs::path& dir, const std::string& yaml) {
  const fs::path file = dir / "pipeline.yaml";
  write_text(file, yaml);
  const ConfigNode cfg = load_pipeline(file);
  BuildOptions bo;
  bo.output_dir = dir / "out";
  const Graph g = build_graph(cfg, file, reg, bo);
  return run_graph(g);
}

}  // namespace augplan::test
