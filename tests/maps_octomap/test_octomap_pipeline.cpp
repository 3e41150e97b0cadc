// In-process pipelines with the real plugins: test camera -> map.octomap -> eval.map, then
// map.octomap_load of the saved file -> eval.map.
#include <catch2/catch.hpp>
#include <filesystem>

#include "augplan/messages.hpp"
#include "augplan/runtime/graph.hpp"
#include "augplan/runtime/pipeline_loader.hpp"
#include "augplan/runtime/plugin_registry.hpp"
#include "augplan/runtime/runner.hpp"
#include "augplan_test_support.hpp"
#include "box_room.hpp"

using namespace augplan;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

std::shared_ptr<const box_room::World> shared_world() {
  static const auto w = std::make_shared<const box_room::World>(box_room::World::furnished_room());
  return w;
}

/// Renders the box room along the test path: depth + info + pose per tick, `count` frames.
class RoomCamera final : public Stage {
 public:
  explicit RoomCamera(StageContext& ctx)
      : count_(static_cast<int>(ctx.params().integer("count"))),
        info_(box_room::camera_info(static_cast<int>(ctx.params().integer("width")),
                                    static_cast<int>(ctx.params().integer("height")))) {}
  void process(Io& io) override {
    if (k_ >= count_) {
      io.end_of_stream();
      return;
    }
    const Eigen::Isometry3d T = box_room::camera_pose(k_++, count_);
    auto d = io.make<DepthImage>();
    d->depth = box_room::render_depth(*shared_world(), info_, T);
    auto i = io.make<CameraInfo>();
    *i = info_;
    i->stamp = io.time();
    auto p = io.make<Pose>();
    p->T_parent_child = T;
    p->child_frame_id = "camera";
    io.emit<DepthImage>("depth", std::move(d));
    io.emit<CameraInfo>("info", std::move(i));
    io.emit<Pose>("pose", std::move(p));
  }

 private:
  int count_;
  CameraInfo info_;
  int k_ = 0;
};

class RoomWorld final : public Stage {
 public:
  explicit RoomWorld(StageContext&) {}
  void process(Io& io) override {
    auto w = io.make<WorldHandle>();
    w->world = shared_world();
    io.emit<WorldHandle>("world", std::move(w));
    io.end_of_stream();
  }
};

PluginRegistry& registry() {
  static PluginRegistry* reg = [] {
    auto* r = new PluginRegistry();
    r->load_library(AUGPLAN_BINARY_DIR "/lib/augplan/plugins/libaugplan_maps_octomap.so");
    r->load_library(AUGPLAN_BINARY_DIR "/lib/augplan/plugins/libaugplan_eval_map.so");
    r->add_builtin("test", {StageSpec::of<RoomCamera>("test.room_camera", "renders the box room")
                                .output<DepthImage>("depth", "")
                                .output<CameraInfo>("info", "")
                                .output<Pose>("pose", "")
                                .param(ParamSpec::integer("count", 12))
                                .param(ParamSpec::integer("width", 320))
                                .param(ParamSpec::integer("height", 240)),
                            StageSpec::of<RoomWorld>("test.room_world", "the box room as a world")
                                .output<WorldHandle>("world", "")});
    return r;
  }();
  return *reg;
}

Graph build(const fs::path& dir, const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  const fs::path file = test::write_file(dir / "p.yaml", yaml);
  BuildOptions o;
  o.output_dir = dir / "out";
  return build_graph(load_pipeline(file, overrides), file, registry(), o);
}

const char* kMapping = R"(
description: box room -> octomap -> evaluation
clock: {dt: 0.1}
stages:
  world: {type: test.room_world}
  camera: {type: test.room_camera, params: {count: 12}}
  map:
    type: map.octomap
    params: {resolution: 0.1, snapshot_every: 3, save_bt: maps/room.bt, save_ot: maps/room.ot}
    inputs: {depth: camera.depth, info: camera.info, pose: camera.pose}
  eval:
    type: eval.map
    params: {resolution: 0.1, bounds: [-4.1, -3.1, -0.1, 4.1, 3.1, 3.1], every: 1}
    inputs: {map: map.map, world: world.world}
)";

const char* kLoading = R"(
description: saved octomap -> evaluation
stages:
  world: {type: test.room_world}
  map:
    type: map.octomap_load
    params: {file: out/maps/room.ot}
  eval:
    type: eval.map
    params: {resolution: 0.1, bounds: [-4.1, -3.1, -0.1, 4.1, 3.1, 3.1]}
    inputs: {map: map.map, world: world.world}
)";

std::vector<const MetricsRecord*> records_of(const RunResult& r, const std::string& stage, bool summary) {
  std::vector<const MetricsRecord*> out;
  for (const auto& rec : r.records)
    if (rec.stage == stage && rec.summary == summary) out.push_back(&rec);
  return out;
}

}  // namespace

TEST_CASE("depth frames -> map.octomap -> eval.map, then the saved file -> eval.map", "[maps_octomap][pipeline]") {
  const fs::path dir = test::temp_dir("octomap_pipeline");
  {
    // Without discretize, rays end at the measured points: fewer voxels behind surfaces are cleared.
    const RunResult exact = run_graph(build(dir, kMapping, {"map.params.discretize=false", "~map.params.save_bt", "~map.params.save_ot"}));
    REQUIRE(exact.ok);
    const Metrics& e = *records_of(exact, "eval", true).at(0)->metrics;
    std::printf("[pipeline eval, octomap 10 cm, no discretize] fp %.4f fn %.4f coverage %.4f rmse %.4f m\n",
                *e.value("fp_rate"), *e.value("fn_rate"), *e.value("coverage"), *e.value("rmse"));
    CHECK(*e.value("fn_rate") == 0.0);
  }
  const Graph g = build(dir, kMapping);
  const RunResult r = run_graph(g);
  INFO(r.error);
  REQUIRE(r.ok);
  CHECK(r.stop_reason == "all sources ended");

  const auto map_records = records_of(r, "map", false);
  REQUIRE(map_records.size() == 12);
  CHECK(*map_records[0]->metrics->value("points") > 70000);
  CHECK(*map_records.back()->metrics->value("nodes") > 10000);
  CHECK(*map_records[2]->metrics->value("snapshot_ms") > 0);
  CHECK(*map_records[1]->metrics->value("snapshot_ms") == 0);
  const auto map_summary = records_of(r, "map", true);
  REQUIRE(map_summary.size() == 1);
  CHECK(*map_summary[0]->metrics->value("frames") == 12);
  CHECK(*map_summary[0]->metrics->value("memory_mb") > 0);

  const auto evals = records_of(r, "eval", false);
  REQUIRE(evals.size() == 4);  // one per snapshot
  const auto final_eval = records_of(r, "eval", true);
  REQUIRE(final_eval.size() == 1);
  const Metrics& m = *final_eval[0]->metrics;
  const double fp = *m.value("fp_rate"), fn = *m.value("fn_rate"), cov = *m.value("coverage"),
               rmse = *m.value("rmse");
  std::printf("[pipeline eval, octomap 10 cm, 12 frames] fp %.4f fn %.4f coverage %.4f rmse %.4f m, voxels %.0f "
              "(free %.0f, occupied %.0f, excluded %.0f)\n",
              fp, fn, cov, rmse, *m.value("voxels"), *m.value("truth_free"), *m.value("truth_occupied"),
              *m.value("truth_excluded"));
  CHECK(*m.value("voxels") == 82 * 62 * 32);
  CHECK(fn < 0.05);  // observed free space is free, but for rays to voxel centres grazing surfaces
  CHECK(fp > 0.3);   // 12 frames of one circle leave much free space unobserved
  CHECK(fp < 0.7);
  CHECK(cov > 0.3);
  CHECK(rmse < 0.2);
  // Coverage only grows as frames come in.
  for (std::size_t i = 1; i < evals.size(); ++i)
    CHECK(*evals[i]->metrics->value("coverage") >= *evals[i - 1]->metrics->value("coverage"));
  CHECK(*evals.back()->metrics->value("fp_rate") == fp);

  REQUIRE(fs::exists(dir / "out/maps/room.bt"));
  REQUIRE(fs::exists(dir / "out/maps/room.ot"));

  // The saved .ot as a map source gives the same labels.
  const Graph g2 = build(dir, kLoading);
  const RunResult r2 = run_graph(g2);
  INFO(r2.error);
  REQUIRE(r2.ok);
  CHECK(r2.ticks == 1);
  const auto loaded = records_of(r2, "eval", true);
  REQUIRE(loaded.size() == 1);
  const Metrics& m2 = *loaded[0]->metrics;
  CHECK(*m2.value("fp_rate") == fp);
  CHECK(*m2.value("fn_rate") == fn);
  CHECK(*m2.value("coverage") == cov);
  CHECK(*m2.value("rmse") == Approx(rmse).margin(0.01));
  // .bt keeps the free/occupied classification too.
  const RunResult r3 = run_graph(build(dir, kLoading, {"map.params.file=" + (dir / "out/maps/room.bt").string()}));
  REQUIRE(r3.ok);
  CHECK(*records_of(r3, "eval", true)[0]->metrics->value("coverage") == cov);
}

TEST_CASE("octomap stages report configuration errors before running", "[maps_octomap][pipeline]") {
  const fs::path dir = test::temp_dir("octomap_pipeline_errors");
  test::write_file(dir / "garbage.bt", "this is not a map\n");
  test::write_file(dir / "out/maps/room.ot", "# Octomap OcTree file\nid ColorOcTree\nsize 1\nres 0.1\ndata\n");
  CHECK_THROWS_WITH(build(dir, kLoading, {"map.params.file=" + (dir / "garbage.bt").string()}),
                    Contains("params.file") && Contains("not an OctoMap file") && Contains("garbage.bt"));
  CHECK_THROWS_WITH(build(dir, kLoading), Contains("ColorOcTree"));
  CHECK_THROWS_WITH(build(dir, kMapping, {"~map.inputs.pose"}), Contains("'info' and 'pose'"));
  CHECK_THROWS_WITH(build(dir, kMapping, {"map.params.prob_hit=0.5"}), Contains("prob_hit"));
  CHECK_THROWS_WITH(build(dir, kMapping, {"map.params.clamping_min=0.6"}), Contains("clamping_min"));
  CHECK_THROWS_WITH(build(dir, kMapping, {"~eval.inputs.world"}), Contains("'world' or 'reference'"));
  CHECK_THROWS_WITH(build(dir, kMapping, {"eval.params.truth=reference"}), Contains("needs input 'reference'"));
}
