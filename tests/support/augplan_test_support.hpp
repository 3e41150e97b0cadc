// Helpers shared by the framework tests: temp folders, the test plugin registry, and running
// pipelines in-process.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "augplan/runtime/graph.hpp"
#include "augplan/runtime/pipeline_loader.hpp"
#include "augplan/runtime/plugin_registry.hpp"
#include "augplan/runtime/runner.hpp"

namespace augplan::test {

namespace fs = std::filesystem;

/// A fresh folder for one test, below the system temp folder.
inline fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("augplan_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// What loading the plugins of `path` says: the PluginError's message, or "loaded".
inline std::string load_error(const std::vector<fs::path>& path) {
  PluginRegistry r;
  try {
    r.load_search_path(path);
  } catch (const PluginError& e) {
    return e.what();
  }
  return "loaded";
}

inline fs::path write_file(const fs::path& path, const std::string& content) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

inline std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// The test plugins plus the core plugins, loaded once per process.
inline const PluginRegistry& test_registry() {
  static PluginRegistry* registry = [] {
    auto* r = new PluginRegistry();
    r->load_search_path({AUGPLAN_BINARY_DIR "/test_plugins/good", AUGPLAN_BINARY_DIR "/lib/augplan/plugins"});
    return r;
  }();
  return *registry;
}

inline Graph build_file(const fs::path& file, const std::vector<std::string>& overrides = {},
                        const fs::path& output_dir = fs::temp_directory_path() / "augplan_test_out") {
  BuildOptions opts;
  opts.output_dir = output_dir;
  return build_graph(load_pipeline(file, overrides), file, test_registry(), opts);
}

/// Builds a pipeline given as YAML text (written to a temp file named `name`).
inline Graph build_text(const std::string& yaml, const std::vector<std::string>& overrides = {},
                        const std::string& name = "pipeline.yaml") {
  const fs::path file = write_file(temp_dir("inline") / name, yaml);
  return build_file(file, overrides);
}

/// Loads and validates; returns the diagnostics (empty when valid).
inline std::vector<Diagnostic> diagnostics_of(const fs::path& file, const std::vector<std::string>& overrides = {}) {
  try {
    build_file(file, overrides);
  } catch (const ConfigError& e) {
    return e.diagnostics();
  }
  return {};
}

}  // namespace augplan::test
