// In-process pipeline: sim.indoor_world + sim.rgbd_camera driven by a test pose source.
#include <catch2/catch.hpp>

#include "augplan/messages.hpp"
#include "augplan/runtime/graph.hpp"
#include "augplan/runtime/pipeline_loader.hpp"
#include "augplan/runtime/plugin_registry.hpp"
#include "augplan/runtime/runner.hpp"
#include "augplan/sim/layout.hpp"
#include "augplan/sim/renderer.hpp"
#include "augplan/sim/sim_world.hpp"
#include "sim_test_util.hpp"

using namespace augplan;
using Catch::Matchers::Contains;

namespace {

/// Camera optical-frame pose number k along a line through room A of four_rooms.
Eigen::Isometry3d test_pose(int k) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = Eigen::Vector3d(0, -1, 0);
  T.linear().col(1) = Eigen::Vector3d(0, 0, -1);
  T.linear().col(2) = Eigen::Vector3d(1, 0, 0);
  T.linear() = Eigen::AngleAxisd(0.3 * k, Eigen::Vector3d::UnitZ()).toRotationMatrix() * T.linear();
  T.translation() = Eigen::Vector3d(-4.0 + 0.3 * k, -2.0, 1.4);
  return T;
}

class PosePath final : public Stage {
 public:
  explicit PosePath(StageContext& ctx) : count_(static_cast<int>(ctx.params().integer("count"))) {}
  void process(Io& io) override {
    if (k_ >= count_) {
      io.end_of_stream();
      return;
    }
    auto p = io.make<Pose>();
    p->T_parent_child = test_pose(k_++);
    io.emit<Pose>("pose", std::move(p));
  }

 private:
  int count_;
  int k_ = 0;
};

struct Collected {
  std::vector<std::shared_ptr<const DepthImage>> depth;
  std::vector<std::shared_ptr<const RgbImage>> rgb;
  std::vector<std::shared_ptr<const LabelImage>> material;
  std::vector<std::shared_ptr<const CameraInfo>> info;
  std::vector<std::shared_ptr<const Pose>> pose;
};
Collected g_collected;

class Collect final : public Stage {
 public:
  explicit Collect(StageContext&) {}
  void process(Io& io) override {
    if (auto d = io.input<DepthImage>("depth")) g_collected.depth.push_back(d);
    if (auto r = io.input<RgbImage>("rgb")) g_collected.rgb.push_back(r);
    if (auto m = io.input<LabelImage>("material")) g_collected.material.push_back(m);
    if (auto i = io.input<CameraInfo>("info")) g_collected.info.push_back(i);
    if (auto p = io.input<Pose>("pose")) g_collected.pose.push_back(p);
  }
};

void register_test_stages(PluginRegistry& reg) {
  reg.add_builtin("test", {StageSpec::of<PosePath>("test.pose_path", "poses along a line")
                               .output<Pose>("pose", "T_world_camera")
                               .param(ParamSpec::integer("count", 4)),
                           StageSpec::of<Collect>("test.collect", "keeps what it receives")
                               .input<DepthImage>("depth", "")
                               .input<RgbImage>("rgb", "")
                               .input<LabelImage>("material", "")
                               .input<CameraInfo>("info", "")
                               .input<Pose>("pose", "")});
}

const char* kPipeline = R"(
description: sim camera test
clock: {dt: 0.25}
seed: 1
stages:
  world:
    type: sim.indoor_world
    params: {layout: four_rooms, seed: 0}
  poses:
    type: test.pose_path
    params: {count: 4}
  camera:
    type: sim.rgbd_camera
    params: {width: 160, height: 120, threads: 2}
    inputs: {world: world.world, pose: poses.pose}
  sink:
    type: test.collect
    inputs: {depth: camera.depth, rgb: camera.rgb, material: camera.material, info: camera.info, pose: camera.pose}
)";

}  // namespace

TEST_CASE("world + camera + pose source run as a pipeline", "[sim][pipeline]") {
  PluginRegistry reg;
  reg.load_library(std::string(AUGPLAN_BINARY_DIR) + "/lib/augplan/plugins/libaugplan_sim.so");
  register_test_stages(reg);
  const auto dir = sim_test::temp_dir("pipeline");
  const auto file = sim_test::write_file(dir / "p.yaml", kPipeline);

  g_collected = {};
  const Graph g = build_graph(load_pipeline(file), file, reg);
  const RunResult r = run_graph(g);
  REQUIRE(r.ok);
  REQUIRE(g_collected.depth.size() == 4);
  REQUIRE(g_collected.rgb.size() == 4);
  REQUIRE(g_collected.material.size() == 4);
  REQUIRE(g_collected.info.size() == 4);
  REQUIRE(g_collected.pose.size() == 4);

  const sim::SimWorld world(sim::load_world_scene("four_rooms", 0));
  const sim::CameraModel cam = sim::CameraModel::from_hfov(160, 120, 69.4);
  for (int k = 0; k < 4; ++k) {
    CHECK(g_collected.depth[k]->stamp == Approx(0.25 * k));
    CHECK(g_collected.depth[k]->depth.width() == 160);
    CHECK(g_collected.material[k]->meaning == "material");
    CHECK(g_collected.info[k]->fx == Approx(cam.fx));
    CHECK(g_collected.info[k]->cx == Approx(79.5));
    CHECK(g_collected.pose[k]->T_parent_child.isApprox(test_pose(k)));
    CHECK(g_collected.pose[k]->child_frame_id == "camera");
    // The pipeline renders exactly what the library renders for that pose.
    sim::RenderOutput out;
    sim::render(world, cam, test_pose(k), {}, out);
    CHECK(g_collected.depth[k]->depth == out.depth);
    CHECK(g_collected.rgb[k]->image == out.bgr);
    CHECK(g_collected.material[k]->labels == out.material);
  }
  g_collected = {};
  std::filesystem::remove_all(dir);
}

TEST_CASE("bad world and camera params are reported at graph-build time", "[sim][pipeline][errors]") {
  PluginRegistry reg;
  reg.load_library(std::string(AUGPLAN_BINARY_DIR) + "/lib/augplan/plugins/libaugplan_sim.so");
  register_test_stages(reg);
  const auto dir = sim_test::temp_dir("pipeline_err");
  const auto file = sim_test::write_file(dir / "p.yaml", kPipeline);
  auto error_of = [&](std::vector<std::string> overrides) -> std::string {
    try {
      build_graph(load_pipeline(file, overrides), file, reg);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "<no error>";
  };
  CHECK_THAT(error_of({"world.params.layout=kitchen"}), Contains("layout") && Contains("unknown world 'kitchen'"));
  sim_test::write_file(dir / "bad.yaml", "objects:\n  - {type: box, center: [0, 0, 1], size: [1, 1, 1], colour: red}\n");
  CHECK_THAT(error_of({"++world.params.file=" + (dir / "bad.yaml").string()}), Contains("bad.yaml:2:") && Contains("unknown key 'colour'"));
  CHECK_THAT(error_of({"++camera.params.camera_offset=[0.1, 0, 0]"}), Contains("pose_frame: body"));
  CHECK_THAT(error_of({"++camera.params.fy=300"}), Contains("fy needs fx"));
  CHECK(error_of({"++camera.params.pose_frame=body", "++camera.params.camera_pitch_deg=10"}) == "<no error>");
  std::filesystem::remove_all(dir);
}

TEST_CASE("sim.random_viewpoints: poses in free space, within the ranges, reproducible by seed", "[sim][pipeline]") {
  PluginRegistry reg;
  reg.load_library(std::string(AUGPLAN_BINARY_DIR) + "/lib/augplan/plugins/libaugplan_sim.so");
  register_test_stages(reg);
  const auto dir = sim_test::temp_dir("viewpoints");
  const auto file = sim_test::write_file(dir / "p.yaml", R"(
seed: 3
stages:
  views:
    type: sim.random_viewpoints
    params: {layout: four_rooms, seed: 0, count: 12, clearance: 0.3, height: [0.5, 2.0], pitch: [-10, 30]}
  camera:
    type: sim.rgbd_camera
    params: {width: 64, height: 48}
    inputs: {world: views.world, pose: views.pose}
  sink:
    type: test.collect
    inputs: {depth: camera.depth, rgb: camera.rgb, material: camera.material, info: camera.info, pose: camera.pose}
)");
  auto run_once = [&](const std::vector<std::string>& overrides) {
    g_collected = {};
    const Graph g = build_graph(load_pipeline(file, overrides), file, reg);
    const RunResult r = run_graph(g);
    REQUIRE(r.ok);
    CHECK(r.ticks == 12);  // ends its stream after the last pose
    std::vector<Eigen::Isometry3d> poses;
    for (const auto& p : g_collected.pose) poses.push_back(p->T_parent_child);
    return poses;
  };
  const auto poses = run_once({});
  REQUIRE(poses.size() == 12);
  const sim::SimWorld world(sim::load_world_scene("four_rooms", 0));
  for (const auto& T : poses) {
    const Eigen::Vector3d c = T.translation();
    CHECK(world.signed_distance(c) >= 0.3 - 1e-9);
    CHECK(c.z() >= 0.5);
    CHECK(c.z() <= 2.0);
    // Optical z axis: pitch below the horizon = positive; within [-10, 30] deg.
    const double pitch = std::asin(-T.linear().col(2).z()) * 180.0 / M_PI;
    CHECK(pitch >= -10.0 - 1e-6);
    CHECK(pitch <= 30.0 + 1e-6);
    CHECK(T.linear().isUnitary(1e-9));
  }
  CHECK(poses.front().translation() != poses.back().translation());
  const auto again = run_once({});
  for (std::size_t k = 0; k < poses.size(); ++k) CHECK(again[k].isApprox(poses[k], 0.0));
  const auto other = run_once({"seed=4"});
  CHECK_FALSE(other[0].isApprox(poses[0]));
  g_collected = {};
  std::filesystem::remove_all(dir);
}
