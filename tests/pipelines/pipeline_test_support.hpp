// Shared by the end-to-end tests of the shipped pipelines: every plugin of this build, and a
// pipeline file built with overrides and an output folder.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "augplan_test_support.hpp"

namespace augplan::test {

inline const PluginRegistry& built_plugins() {
  static PluginRegistry* r = [] {
    auto* reg = new PluginRegistry();
    reg->load_search_path({AUGPLAN_BINARY_DIR "/lib/augplan/plugins"});
    return reg;
  }();
  return *r;
}

inline Graph build_pipeline(const std::filesystem::path& file, const std::vector<std::string>& overrides,
                            const std::filesystem::path& out) {
  BuildOptions o;
  o.output_dir = out;
  return build_graph(load_pipeline(file, overrides), file, built_plugins(), o);
}

}  // namespace augplan::test
