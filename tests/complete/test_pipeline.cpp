// In-process pipelines with the built plugins: 7-Scenes -> sparsify.gradient -> complete.* ->
// eval.depth, and validation-time failure of a bad model.
#include <catch2/catch.hpp>
#include <fstream>
#include <unistd.h>

#include "augplan/messages.hpp"
#include "augplan/runtime/graph.hpp"
#include "augplan/runtime/pipeline_loader.hpp"
#include "augplan/runtime/plugin_registry.hpp"
#include "augplan/runtime/runner.hpp"
#include "depth_test_data.hpp"
#include "onnx_writer.hpp"
#include "augplan_test_support.hpp"

using namespace augplan;
namespace fs = std::filesystem;

namespace {

fs::path dir() {
  static const fs::path d = augplan::test::temp_dir("complete_pipeline");
  return d;
}

const PluginRegistry& registry() {
  static PluginRegistry* reg = [] {
    auto* r = new PluginRegistry();
    for (const char* n : {"datasets", "sparsify", "complete", "eval_depth"})
      r->load_library(fs::path(AUGPLAN_BINARY_DIR) / "lib/augplan/plugins" / (std::string("libaugplan_") + n + ".so"));
    return r;
  }();
  return *reg;
}

// 320x240 model: depth = prior_nearest, b = 0.1 m.
fs::path write_model() {
  test::onnx::Model m;
  m.input_shape = {1, 4, 240, 320};
  test::onnx::add_pointwise(m, "depth", {0, 0, 0, 1}, 0.0f);
  test::onnx::add_pointwise(m, "b", {0, 0, 0, 0}, 0.1f);
  const fs::path p = dir() / "prior320.onnx";
  m.write(p.string());
  std::ofstream(dir() / "prior320.yaml") << R"(format: augplan.depth_completion/1
z_max: 10.0
input:
  width: 320
  height: 240
  channels: [{source: grey}, {source: sparse_depth}, {source: valid_mask}, {source: prior_nearest}]
output:
  depth: {name: depth}
  laplace_scale: {name: b}
)";
  return p;
}

std::string pipeline(const fs::path& model) {
  std::string y = "clock: {dt: 0.1}\nstages:\n  src:\n    type: dataset.7scenes\n    params: {folder: \"" +
                  (test::shared_data() / "7scenes_redkitchen_50").string() +
                  "\", max_frames: 3, stride: 10, width: 320, height: 240}\n"
                  "  sparse:\n    type: sparsify.gradient\n    inputs: {rgb: src.rgb, depth: src.depth}\n";
  for (const char* c : {"nearest", "ip_basic", "network"}) {
    y += std::string("  ") + c + ":\n    type: complete." + c + "\n    inputs: {rgb: src.rgb, depth: sparse.depth}\n";
    if (std::string(c) == "network") y += "    params: {model: \"" + model.string() + "\"}\n";
    y += std::string("  eval_") + c + ":\n    type: eval.depth\n    inputs: {prediction: " + c +
         ".depth, truth: src.depth, sparse: sparse.depth}\n";
  }
  return y;
}

const Metrics& summary(const RunResult& r, const std::string& stage) {
  for (const auto& rec : r.records)
    if (rec.stage == stage && rec.summary) return *rec.metrics;
  FAIL("no summary from " << stage);
  throw;
}

}  // namespace

TEST_CASE("pipeline: 7-Scenes -> sparsify.gradient -> complete.{nearest,ip_basic,network} -> eval.depth", "[complete][pipeline]") {
  AUGPLAN_REQUIRE_SHARED_DATA();
  const fs::path file = dir() / "complete.yaml";
  std::ofstream(file) << pipeline(write_model());
  const Graph g = build_graph(load_pipeline(file), file, registry());
  const RunResult r = run_graph(g);
  REQUIRE(r.ok);
  const Metrics& nn = summary(r, "eval_nearest");
  const Metrics& ip = summary(r, "eval_ip_basic");
  const Metrics& net = summary(r, "eval_network");
  CHECK(*nn.value("frames") == 3);
  CHECK(*nn.value("pixel.missing_fraction") == 0.0);  // every pixel filled
  CHECK(*nn.value("pixel.delta1") > 0.97);
  CHECK(*ip.value("pixel.delta1") > 0.97);
  CHECK(*nn.value("pixel.unobserved.rmse") > *nn.value("pixel.rmse"));  // measured pixels are exact
  // The prior-copy network reproduces the nearest fill; its b = 0.1 m is calibrated or not.
  CHECK(*net.value("pixel.rmse") == Approx(*nn.value("pixel.rmse")).epsilon(1e-4));
  CHECK(*net.value("pixel.calib.pixels") > 0);
  CHECK(net.value("pixel.calib.nll"));
  std::printf("7-Scenes (3 frames, 320x240, phi 0.25): nearest RMSE %.3f d1 %.4f | ip_basic RMSE %.3f d1 %.4f | "
              "network(prior copy) NLL %.3f\n",
              *nn.value("pixel.rmse"), *nn.value("pixel.delta1"), *ip.value("pixel.rmse"), *ip.value("pixel.delta1"),
              *net.value("pixel.calib.nll"));
  for (const auto& t : r.timings) std::printf("  %-14s %.2f ms/frame\n", t.name.c_str(), t.mean_s * 1e3);
}

TEST_CASE("pipeline: a corrupt model fails at validation, naming the parameter", "[complete][pipeline]") {
  AUGPLAN_REQUIRE_SHARED_DATA();
  const fs::path bad = dir() / "corrupt.onnx";
  std::ofstream(bad) << "not an onnx file";
  std::ofstream(dir() / "corrupt.yaml") << "format: augplan.depth_completion/1\nz_max: 10\ninput: {width: 320, height: "
                                          "240, channels: [{source: sparse_depth}]}\noutput: {depth: {}}\n";
  const fs::path file = dir() / "bad.yaml";
  std::ofstream(file) << pipeline(bad);
  try {
    build_graph(load_pipeline(file), file, registry());
    FAIL("expected a ConfigError");
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    CHECK_THAT(msg, Catch::Matchers::Contains("stage 'network': key 'params.model': cannot load ONNX model '" + bad.string() + "'"));
  }
}
