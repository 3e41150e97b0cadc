// libFuzzer target: arbitrary bytes as a pipeline file (plus a fixed override) through the
// loader and the graph validator. Any crash, hang or sanitizer report is a bug; ConfigError is
// the expected outcome for bad input.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "augplan/messages.hpp"
#include "augplan/runtime/graph.hpp"
#include "augplan/runtime/pipeline_loader.hpp"
#include "augplan/runtime/plugin_registry.hpp"
#include "fuzz_support.hpp"

namespace {

using namespace augplan;

struct Nop final : Stage {
  explicit Nop(StageContext&) {}
  void process(Io&) override {}
};

const PluginRegistry& registry() {
  static PluginRegistry* r = [] {
    auto* reg = new PluginRegistry();
    std::vector<StageSpec> specs;
    specs.push_back(StageSpec::of<Nop>("fuzz.source", "").output<Pose>("pose", "").output<Metrics>("m", ""));
    specs.push_back(StageSpec::of<Nop>("fuzz.sink", "")
                        .input<Pose>("pose", "")
                        .optional_input<Metrics>("m", "")
                        .latched_input<Goal>("goal", "", false)
                        .output<Pose>("out", "")
                        .param(ParamSpec::real("x", 1).range(0, 10))
                        .param(ParamSpec::string("mode", "a").one_of({"a", "b"}))
                        .param(ParamSpec::reals("v", {1, 2, 3}).with_length(3))
                        .param(ParamSpec::matrix("w").make_optional())
                        .param(ParamSpec::strings("s", {}))
                        .param(ParamSpec::integer("n", 1))
                        .param(ParamSpec::boolean("b", true))
                        .param(ParamSpec::output_path("o", "x.bin")));
    reg->add_builtin("fuzz", std::move(specs));
    return reg;
  }();
  return *r;
}

const std::filesystem::path& input_file() {
  static const std::filesystem::path p = augplan::fuzz::scratch_dir() / "p.yaml";
  return p;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  {
    std::ofstream out(input_file(), std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    ConfigNode root = load_pipeline(input_file(), {"++seed=1"});
    (void)to_yaml(root);
    Graph g = build_graph(root, input_file(), registry());
    (void)to_dot(g);
  } catch (const ConfigError&) {
  }
  return 0;
}
