// In-process pipelines through the built plugin: a test source feeds map.tsdf; map.load reads
// the saved file back.
#include <catch2/catch.hpp>

#include <filesystem>

#include "augplan/messages.hpp"
#include "augplan_test_support.hpp"
#include "scenes.hpp"

using namespace augplan;
using namespace maps_test;

namespace {

class FrameSource final : public Stage {
 public:
  explicit FrameSource(StageContext& ctx) : count_(static_cast<int>(ctx.params().integer("count"))) {}
  void process(Io& io) override {
    if (k_ >= count_) {
      io.end_of_stream();
      return;
    }
    const Camera cam;
    const Eigen::Isometry3d T = loop_poses(count_)[k_++];
    auto d = io.make<DepthImage>();
    d->depth = Image<float>(cam.width, cam.height);
    d->depth.storage() = render(sphere_scene, cam, T);
    auto info = io.make<CameraInfo>();
    info->width = cam.width, info->height = cam.height;
    info->fx = info->fy = cam.f, info->cx = cam.cx, info->cy = cam.cy;
    auto pose = io.make<Pose>();
    pose->T_parent_child = T;
    io.emit<DepthImage>("depth", std::move(d));
    io.emit<CameraInfo>("info", std::move(info));
    io.emit<Pose>("pose", std::move(pose));
  }

 private:
  int count_;
  int k_ = 0;
};

std::vector<std::shared_ptr<const MapHandle>> g_maps;
class Collect final : public Stage {
 public:
  explicit Collect(StageContext&) {}
  void process(Io& io) override {
    if (auto m = io.input<MapHandle>("map")) g_maps.push_back(m);
  }
};

PluginRegistry& registry() {
  static PluginRegistry* reg = [] {
    auto* r = new PluginRegistry();
    r->load_library(std::string(AUGPLAN_BINARY_DIR) + "/lib/augplan/plugins/libaugplan_maps.so");
    r->add_builtin("maps_test", {StageSpec::of<FrameSource>("test.frames", "analytic depth frames")
                                     .output<DepthImage>("depth", "")
                                     .output<CameraInfo>("info", "")
                                     .output<Pose>("pose", "")
                                     .param(ParamSpec::integer("count", 4)),
                                 StageSpec::of<Collect>("test.collect_map", "keeps map handles").input<MapHandle>("map", "")});
    return r;
  }();
  return *reg;
}

}  // namespace

TEST_CASE("map.tsdf in a pipeline emits snapshots and writes map, mesh and slice, map.load reads it", "[maps][pipeline]") {
  const auto dir = test::temp_dir("maps_pipeline");
  const auto file = test::write_file(dir / "p.yaml", R"(
description: map pipeline test
clock: {dt: 0.1}
stages:
  frames: {type: test.frames, params: {count: 5}}
  map:
    type: map.tsdf
    params: {voxel_size: 0.1, save: out/map.apmap, mesh_file: out/mesh.ply, slice_png: out/slice.png, slice_height: 1.0}
    inputs: {depth: frames.depth, info: frames.info, pose: frames.pose}
  sink: {type: test.collect_map, inputs: {map: map.map}}
)");
  g_maps.clear();
  BuildOptions opts;
  opts.output_dir = dir;
  const Graph g = build_graph(load_pipeline(file), file, registry(), opts);
  const RunResult r = run_graph(g);
  REQUIRE(r.ok);
  REQUIRE(g_maps.size() == 5);
  const auto& last = g_maps.back()->map;
  CHECK(last->backend() == "tsdf");
  CHECK(last->resolution() == Approx(0.1));
  // Unknown space within 3 m of the camera became obstacles (default occupied sphere).
  CHECK(last->state({0.9, 0.2, 1.0}) == VoxelState::Occupied);
  const Eigen::Vector3d seen = loop_poses(5)[2] * Eigen::Vector3d(0, 0, 1.0);  // 1 m in front of camera 2
  CHECK(last->state(seen) == VoxelState::Free);
  const auto d0 = last->distance(seen);
  REQUIRE(d0);
  CHECK(d0->distance > 0.3);
  CHECK(g_maps.front()->map != last);
  bool has_metrics = false;
  for (const auto& rec : r.records)
    if (rec.stage == "map" && rec.metrics->value("integration_ms")) has_metrics = true;
  CHECK(has_metrics);
  CHECK(std::filesystem::file_size(dir / "out/map.apmap") > 1000);
  CHECK(std::filesystem::file_size(dir / "out/mesh.ply") > 1000);
  CHECK(std::filesystem::file_size(dir / "out/slice.png") > 100);

  const auto file2 = test::write_file(dir / "load.yaml", R"(
description: load a map
clock: {dt: 0.1}
stages:
  map: {type: map.load, params: {file: out/map.apmap}}
  sink: {type: test.collect_map, inputs: {map: map.map}}
)");
  g_maps.clear();
  const Graph g2 = build_graph(load_pipeline(file2), file2, registry(), opts);
  REQUIRE(run_graph(g2).ok);
  REQUIRE(g_maps.size() == 1);
  const auto d1 = g_maps[0]->map->distance(seen);
  REQUIRE(d1);
  CHECK(d1->distance == Approx(d0->distance));

  // A bad map file is reported at graph-build time, naming the key.
  test::write_file(dir / "bad.apmap", "garbage, certainly not an augplan map file");
  const auto file3 = test::write_file(dir / "bad.yaml", R"(
description: bad map
stages:
  map: {type: map.load, params: {file: bad.apmap}}
)");
  CHECK_THROWS_WITH(build_graph(load_pipeline(file3), file3, registry(), opts), Catch::Matchers::Contains("bad magic"));
}
