// plan.local_explorer as a real plugin in the closed loop world -> camera -> map -> planner ->
// MAV (back edge), on a small two-room world: the goal lies behind a wall, reachable only through
// a doorway, in space that is unknown at the start. Also: parameter errors through the pipeline.
#include <catch2/catch.hpp>

#include <filesystem>
#include <mutex>

#include "augplan/messages.hpp"
#include "augplan_test_support.hpp"
#include "collecting_sink.hpp"

using namespace augplan;

namespace {

// Keeps the run alive until clock.duration (sim.indoor_world ends its stream on tick 0 and the
// MAV does not keep a run alive).
class Ticker final : public Stage {
 public:
  explicit Ticker(StageContext&) {}
  void process(Io&) override {}
};

const PluginRegistry& registry() {
  static PluginRegistry* reg = [] {
    auto* r = new PluginRegistry();
    r->load_search_path({AUGPLAN_BINARY_DIR "/lib/augplan/plugins"});
    r->add_builtin("explore_test", {test::collecting_sink_spec(), StageSpec::of<Ticker>("test.ticker", "runs every tick")});
    return r;
  }();
  return *reg;
}

// 7 x 4 x 2.5 m, split at x = 3.5 by a wall with a 1.6 m doorway at y in [-0.3, 1.3].
constexpr const char* kWorld = R"(
name: explore_two_rooms
shell: {min: [0, -2, 0], max: [7, 2, 2.5], thickness: 0.2, floor: wood, ceiling: {appearance: paint}, walls: noise}
walls:
  - {from: [3.5, -2], to: [3.5, 2], thickness: 0.15, appearance: noise, openings: [{at: 2.5, width: 1.6}]}
)";

// The map backends the loop must fly with, as map-stage YAML with the online study's planning
// spheres (configs/maps/online/): the swap the MapQuery contract promises.
constexpr const char* kTsdfMap =
    "{type: map.tsdf, inputs: {depth: camera.depth, info: camera.info, pose: camera.pose}, "
    "params: {voxel_size: 0.1, max_ray_length: 5.0, clearing_distance: 5.0, occupied_sphere_radius: 3.0, "
    "clear_sphere_radius: 1.0}}";
constexpr const char* kOctomapMap =
    "{type: map.octomap, inputs: {depth: camera.depth, info: camera.info, pose: camera.pose}, "
    "params: {resolution: 0.1, max_range: 5.0, max_distance: 2.0, unknown_is_occupied: true, "
    "clear_sphere_radius: 1.0}}";

std::string pipeline(const std::string& planner_params, const std::string& map = kTsdfMap) {
  return R"(
clock: {dt: 0.25, duration: 30.0}
seed: 3
stages:
  world: {type: sim.indoor_world, params: {file: world.yaml}}
  ticker: {type: test.ticker}
  mav:
    type: sim.mav
    inputs: {trajectory: planner.trajectory~}
    params: {start_position: [1.0, 0.0, 1.2], start_yaw: 0.0}
  camera:
    type: sim.rgbd_camera
    inputs: {world: world.world, pose: mav.camera_pose}
    params: {width: 160, height: 120, hfov_deg: 69.4}
  map: )" + map + R"(
  planner:
    type: plan.local_explorer
    inputs: {state: mav.state, map: map.map}
    params: {)" + planner_params + R"(}
  states: {type: test.sink, inputs: {in: mav.state}, params: {key: state}}
  worlds: {type: test.sink, inputs: {in: world.world}, params: {key: world}}
  reports: {type: test.sink, inputs: {in: planner.report}, params: {key: report}}
)";
}

RunResult run(const std::string& yaml, const std::string& name) {
  const auto dir = test::temp_dir("explore_" + name);
  test::write_file(dir / "world.yaml", kWorld);
  const auto file = test::write_file(dir / "pipeline.yaml", yaml);
  BuildOptions opts;
  opts.output_dir = dir / "out";
  const Graph g = build_graph(load_pipeline(file), file, registry(), opts);
  {
    std::lock_guard<std::mutex> lock(test::collected().mutex);
    test::collected().packets.clear();
  }
  return run_graph(g);
}

std::string error_of(const std::string& yaml) {
  try {
    const RunResult r = run(yaml, "bad");
    return r.ok ? "" : r.error;
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("closed loop: the explorer flies through unknown space and a doorway to the goal", "[explore][pipeline]") {
  const Eigen::Vector3d goal(6.0, -1.0, 1.2);
#ifdef AUGPLAN_TEST_OCTOMAP
  const std::string backend = GENERATE(as<std::string>{}, "tsdf", "octomap");
#else
  const std::string backend = "tsdf";
#endif
  INFO("map backend " << backend);
  const RunResult r = run(pipeline("goal: [6.0, -1.0, 1.2], collision_radius: 0.35, goal_tolerance: 0.3",
                                   backend == "tsdf" ? kTsdfMap : kOctomapMap),
                          "loop_" + backend);
  INFO(r.error);
  REQUIRE(r.ok);
  auto& got = test::collected().packets;
  const auto world = message_cast<WorldHandle>(got.at("world").at(0))->world;
  const auto& states = got.at("state");
  REQUIRE(states.size() == 120);  // 30 s at 4 Hz: the ticker keeps the run going
  // Known answer: at the start the goal is unknown space behind the wall.
  CHECK(world->signed_distance(goal) > 0.5);
  double min_clearance = 1e9, closest = 1e9;
  std::size_t reached_at = 0;
  for (std::size_t k = 0; k < states.size(); ++k) {
    const auto s = message_cast<VehicleState>(states[k]);
    min_clearance = std::min(min_clearance, world->signed_distance(s->position));
    const double d = (s->position - goal).norm();
    if (d < closest) closest = d;
    if (d <= 0.35 && reached_at == 0) reached_at = k;
    // Crossing the wall plane x = 3.5 happens in the doorway (y in [-0.3, 1.3]).
    if (std::abs(s->position.x() - 3.5) < 0.1) CHECK((s->position.y() > -0.3 && s->position.y() < 1.3));
    // v_max, perfect tracking: the seed is timed to v_max (or 2 % above the start speed), and
    // loco, which keeps those times, may bend it a little faster (docs/online-planning.md).
    CHECK(s->velocity.norm() <= 1.02);
  }
  INFO("closest approach " << closest << " m, min clearance " << min_clearance << " m");
  CHECK(closest <= 0.35);
  CHECK(reached_at > 0);  // tick 42 (10.5 s) when written
  bool crossed = false;
  for (const auto& m : states) crossed = crossed || message_cast<VehicleState>(m)->position.x() > 3.6;
  CHECK(crossed);
  // Never closer to the true geometry than the collision radius minus a map voxel.
  CHECK(min_clearance > 0.25);

  // Reports: re-plans at 4 Hz, the first ones planned, then one "reached".
  const auto& reports = got.at("report");
  REQUIRE(reports.size() >= 10);
  int planned = 0, reached = 0;
  for (const auto& m : reports) {
    const auto rec = message_cast<Metrics>(m);
    for (const auto& [k, v] : rec->labels)
      if (k == "status") planned += v == "planned", reached += v == "reached";
    CHECK(rec->value("replan_ms"));
    CHECK(rec->value("n_candidates"));
  }
  CHECK(planned >= 10);
  CHECK(reached == 1);
}

TEST_CASE("closed loop: bad planner parameters are reported with their key", "[explore][pipeline]") {
  const std::string horizon = error_of(pipeline("goal: [6, -1, 1.2], horizon: 0.3"));
  INFO(horizon);
  CHECK_THAT(horizon, Catch::Contains("horizon") && Catch::Contains("min_step"));
  const std::string no_goal = error_of(pipeline("horizon: 2.0"));
  INFO(no_goal);
  CHECK_THAT(no_goal, Catch::Contains("goal"));
  const std::string short_goal = error_of(pipeline("goal: [6, -1]"));
  INFO(short_goal);
  CHECK_THAT(short_goal, Catch::Contains("goal"));
  const std::string negative = error_of(pipeline("goal: [6, -1, 1.2], n_candidates: -2"));
  INFO(negative);
  CHECK_THAT(negative, Catch::Contains("n_candidates"));
}
