// The sparsify plugin in a pipeline: dataset.7scenes -> sparsify.* ; metrics records and
// validation-time parameter errors.
#include <catch2/catch.hpp>
#include <fstream>
#include <unistd.h>

#include "augplan/messages.hpp"
#include "augplan/runtime/graph.hpp"
#include "augplan/runtime/pipeline_loader.hpp"
#include "augplan/runtime/plugin_registry.hpp"
#include "augplan/runtime/runner.hpp"
#include "collecting_sink.hpp"
#include "depth_test_data.hpp"

using namespace augplan;
namespace fs = std::filesystem;

namespace {

fs::path write_pipeline(const std::string& name, const std::string& yaml) {
  const fs::path dir = fs::temp_directory_path() / ("augplan_sparsify_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / name;
  std::ofstream(file) << yaml;
  return file;
}

/// Emits one 3x1 depth image [1, 5, 12] m with a Laplace-scale confidence [0.1, 0.5, 2.0] m.
class ConfidentDepth final : public Stage {
 public:
  explicit ConfidentDepth(StageContext&) {}
  void process(Io& io) override {
    if (io.tick() > 0) return io.end_of_stream();
    auto d = io.make<DepthImage>();
    d->depth = Image<float>(3, 1, 1);
    d->confidence = Image<float>(3, 1, 1);
    const float z[] = {1.0f, 5.0f, 12.0f}, b[] = {0.1f, 0.5f, 2.0f};
    for (int u = 0; u < 3; ++u) d->depth.at(u, 0) = z[u], d->confidence->at(u, 0) = b[u];
    d->confidence_kind = "laplace_scale";
    io.emit<DepthImage>("depth", std::move(d));
  }
};

const PluginRegistry& registry() {
  static PluginRegistry* reg = [] {
    auto* r = new PluginRegistry();
    for (const char* n : {"datasets", "sparsify"})
      r->load_library(fs::path(AUGPLAN_BINARY_DIR) / "lib/augplan/plugins" / (std::string("libaugplan_") + n + ".so"));
    r->add_builtin("sparsify_test", {StageSpec::of<ConfidentDepth>("test.confident_depth", "depth + confidence")
                                         .output<DepthImage>("depth", ""),
                                     test::collecting_sink_spec()});
    return r;
  }();
  return *reg;
}

std::string source_yaml() {
  return "clock: {dt: 0.1}\nstages:\n  src:\n    type: dataset.7scenes\n    params: {folder: \"" +
         (test::shared_data() / "7scenes_redkitchen_50").string() + "\", max_frames: 3, width: 320, height: 240}\n";
}

std::vector<double> values_of(const RunResult& r, const std::string& stage, const std::string& key) {
  std::vector<double> v;
  for (const auto& rec : r.records)
    if (rec.stage == stage && !rec.summary)
      if (auto x = rec.metrics->value(key)) v.push_back(*x);
  return v;
}

}  // namespace

TEST_CASE("pipeline: 7-Scenes -> sparsify.gradient / uniform / range", "[sparsify][pipeline]") {
  AUGPLAN_REQUIRE_SHARED_DATA();
  const fs::path file = write_pipeline("sparsify.yaml", source_yaml() + R"(
  grad:
    type: sparsify.gradient
    inputs: {rgb: src.rgb, depth: src.depth}
  uni:
    type: sparsify.uniform
    inputs: {rgb: src.rgb, depth: src.depth}
    params: {samples: 500}
  range:
    type: sparsify.range
    inputs: {depth: src.depth}
    params: {z_max: 2.0}
)");
  const Graph g = build_graph(load_pipeline(file), file, registry());
  const RunResult r1 = run_graph(g);
  REQUIRE(r1.ok);
  const auto mask = values_of(r1, "grad", "mask_fraction");
  REQUIRE(mask.size() == 3);
  for (double m : mask) CHECK(m == Approx(0.25).margin(1e-6));
  for (double d : values_of(r1, "grad", "dilated_fraction")) CHECK(d > 0.35);
  for (double s : values_of(r1, "uni", "samples")) CHECK(s == 500);
  for (double k : values_of(r1, "range", "kept_of_valid")) CHECK((k > 0.0 && k < 1.0));
  // Same graph seed: identical metrics (uniform sampling included).
  const RunResult r2 = run_graph(g);
  CHECK(metrics_json(g, r1) == metrics_json(g, r2));
  for (const auto& t : r1.timings)
    if (t.name == "grad") std::printf("sparsify.gradient in the pipeline (320x240): %.2f ms/frame\n", t.mean_s * 1e3);
}

TEST_CASE("pipeline: bad sparsify parameters fail at validation", "[sparsify][pipeline]") {
  AUGPLAN_REQUIRE_SHARED_DATA();
  const fs::path file = write_pipeline("bad.yaml", source_yaml() + R"(
  grad:
    type: sparsify.gradient
    inputs: {rgb: src.rgb, depth: src.depth}
    params: {blur_kernel: 4, z_min: 1.0}
)");
  try {
    build_graph(load_pipeline(file), file, registry());
    FAIL("expected a ConfigError");
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    CHECK_THAT(msg, Catch::Matchers::Contains("blur_kernel"));
    CHECK_THAT(msg, Catch::Matchers::Contains("must be 0 (from sigma) or an odd size, got 4"));
  }
}

TEST_CASE("pipeline: sparsify.range keeps the confidence of the pixels it keeps", "[sparsify][pipeline]") {
  const fs::path f = write_pipeline("confidence.yaml", R"(
stages:
  src: {type: test.confident_depth}
  cut: {type: sparsify.range, inputs: {depth: src.depth}, params: {z_max: 10.0}}
  out: {type: test.sink, inputs: {in: cut.depth}, params: {key: range_confidence}}
)");
  auto& c = test::collected();
  c.packets.clear();
  BuildOptions opts;
  opts.output_dir = f.parent_path() / "out";
  const RunResult r = run_graph(build_graph(load_pipeline(f), f, registry(), opts));
  REQUIRE(r.ok);
  REQUIRE(c.packets["range_confidence"].size() == 1);
  const auto d = message_cast<DepthImage>(c.packets["range_confidence"][0]);
  CHECK(d->depth.at(0, 0) == 1.0f);
  CHECK(d->depth.at(1, 0) == 5.0f);
  CHECK(d->depth.at(2, 0) == 0.0f);  // beyond z_max
  REQUIRE(d->confidence);
  CHECK(d->confidence_kind == "laplace_scale");
  CHECK(d->confidence->at(0, 0) == 0.1f);
  CHECK(d->confidence->at(1, 0) == 0.5f);
  c.packets.clear();
}
