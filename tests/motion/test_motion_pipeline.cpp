// sim.path_follower and sim.mav as real plugins: stream end, camera pose, and a closed loop
// in which a test planner sends trajectories back to the MAV over a back edge.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>

#include "augplan/messages.hpp"
#include "augplan/runtime/graph.hpp"
#include "augplan/runtime/pipeline_loader.hpp"
#include "augplan/runtime/plugin_registry.hpp"
#include "augplan/runtime/runner.hpp"
#include "augplan/stage.hpp"
#include "collecting_sink.hpp"

using namespace augplan;

namespace {

std::mutex& g_mutex = test::collected().mutex;
auto& g_sink = test::collected().packets;

// Sends a 1 m/s straight line along +x (2 s) at t = 0.5 s, then at t = 1.5 s replaces it by a
// line along +y from the state it sees, starting at the next tick.
class LinePlanner final : public Stage {
 public:
  explicit LinePlanner(StageContext&) {}
  void process(Io& io) override {
    auto st = io.input<VehicleState>("state");
    Eigen::Vector3d dir;
    if (std::abs(io.time() - 0.5) < 1e-9) dir = Eigen::Vector3d(1, 0, 0);
    else if (std::abs(io.time() - 1.5) < 1e-9) dir = Eigen::Vector3d(0, 1, 0);
    else return;
    auto tr = io.make<Trajectory>();
    tr->status = PlanStatus::Success;
    tr->t_start = io.time() + 0.1;  // the back edge delivers it on the next tick
    PolynomialSegment s;
    s.duration = 2.0;
    s.coefficients = Eigen::MatrixXd::Zero(3, 2);
    // Start where the vehicle will be at t_start (it moves with st->velocity meanwhile).
    s.coefficients.col(0) = st->position + 0.1 * st->velocity;
    s.coefficients.col(1) = dir;
    tr->segments = {s};
    io.emit("trajectory", std::shared_ptr<const Trajectory>(tr));
  }
};

RunResult run(const std::string& yaml, const std::string& name) {
  PluginRegistry reg;
  reg.load_search_path({AUGPLAN_BINARY_DIR "/lib/augplan/plugins"});
  std::vector<StageSpec> specs;
  specs.push_back(StageSpec::of<LinePlanner>("test.line_planner", "test planner")
                      .input<VehicleState>("state", "vehicle state")
                      .output<Trajectory>("trajectory", "trajectories"));
  specs.push_back(test::collecting_sink_spec());
  reg.add_builtin("motion_test", std::move(specs));
  const auto dir = std::filesystem::temp_directory_path() / ("augplan_test_motion_" + name);
  std::filesystem::create_directories(dir);
  const auto file = dir / "pipeline.yaml";
  std::ofstream(file) << yaml;
  const Graph g = build_graph(load_pipeline(file), file, reg);
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    g_sink.clear();
  }
  RunResult r = run_graph(g);
  std::filesystem::remove_all(dir);
  return r;
}

template <typename T>
std::shared_ptr<const T> at(const std::string& key, std::size_t i) {
  return message_cast<T>(g_sink.at(key).at(i));
}

}  // namespace

TEST_CASE("pipeline: path follower drives a camera pose and ends its stream", "[motion][pipeline]") {
  const RunResult r = run(R"(
clock: {dt: 0.1, duration: 60.0}
stages:
  body:
    type: sim.path_follower
    params: {waypoints: [[0, 0, 1], [2, 0, 1], [2, 1, 1]], speed: 2.0, camera_pitch: 20.0}
  poses: {type: test.sink, inputs: {in: body.pose}, params: {key: pose}}
  cams: {type: test.sink, inputs: {in: body.camera_pose}, params: {key: cam}}
  states: {type: test.sink, inputs: {in: body.state}, params: {key: state}}
)", "follower");
  INFO(r.error);
  REQUIRE(r.ok);
  CHECK(r.stop_reason == "all sources ended");
  // 3 m at 2 m/s: arrives at 1.5 s = tick 15; 16 packets.
  REQUIRE(g_sink.at("pose").size() == 16);
  CHECK(r.ticks == 16);
  CHECK(at<Pose>("pose", 10)->T_parent_child.translation().isApprox(Eigen::Vector3d(2, 0, 1)));
  CHECK(at<Pose>("pose", 15)->T_parent_child.translation().isApprox(Eigen::Vector3d(2, 1, 1)));
  CHECK(at<VehicleState>("state", 5)->velocity.isApprox(Eigen::Vector3d(2, 0, 0)));
  // Camera optical axis: body x pitched 20 deg down; heading +x on the first leg.
  const auto cam = at<Pose>("cam", 3);
  const double p = 20.0 * 3.14159265358979323846 / 180;
  CHECK(cam->T_parent_child.linear().col(2).isApprox(Eigen::Vector3d(std::cos(p), 0, -std::sin(p))));
  CHECK(cam->child_frame_id == "camera");
  // Second leg heads +y: camera z rotates with the body.
  const auto cam2 = at<Pose>("cam", 13);
  CHECK(cam2->T_parent_child.linear().col(2).isApprox(Eigen::Vector3d(0, std::cos(p), -std::sin(p))));
}

TEST_CASE("pipeline: MAV in a closed loop with a planner over a back edge", "[motion][pipeline]") {
  const std::string yaml = R"(
clock: {dt: 0.1, duration: 5.0}
stages:
  mav:
    type: sim.mav
    inputs: {trajectory: planner.trajectory~}
    params: {start_position: [1, 1, 2], yaw_time_constant: 0.0}
  planner:
    type: test.line_planner
    inputs: {state: mav.state}
  states: {type: test.sink, inputs: {in: mav.state}, params: {key: state}}
)";
  const RunResult r = run(yaml, "mav");
  INFO(r.error);
  REQUIRE(r.ok);
  const auto& s = g_sink.at("state");
  REQUIRE(s.size() == 50);  // every tick until the 5 s limit
  auto pos = [&](int k) { return message_cast<VehicleState>(s.at(k))->position; };
  // Hover until the first trajectory starts at t = 0.6.
  for (int k = 0; k <= 5; ++k) CHECK(pos(k).isApprox(Eigen::Vector3d(1, 1, 2)));
  // Along +x at 1 m/s from 0.6 s ...
  CHECK(pos(10).isApprox(Eigen::Vector3d(1.4, 1, 2), 1e-12));
  CHECK(pos(16).isApprox(Eigen::Vector3d(2.0, 1, 2), 1e-12));
  // ... replaced at 1.6 s by +y from (2, 1, 2), which ends at 3.6 s: hold (2, 3, 2).
  CHECK(pos(26).isApprox(Eigen::Vector3d(2.0, 2.0, 2), 1e-12));
  for (int k = 36; k < 50; ++k) CHECK(pos(k).isApprox(Eigen::Vector3d(2.0, 3.0, 2), 1e-12));
  CHECK(message_cast<VehicleState>(s.at(45))->velocity.norm() == 0.0);
  // Yaw turned to +y (90 deg/s limit: 90 deg within 1 s of the turn).
  CHECK(message_cast<VehicleState>(s.at(30))->yaw == Approx(3.14159265358979323846 / 2));
}

TEST_CASE("pipeline: bad motion parameters are reported with their key", "[motion][pipeline]") {
  auto message_of = [](const std::string& yaml) -> std::string {
    try {
      run(yaml, "bad");
    } catch (const std::exception& e) {
      return e.what();
    }
    return "";
  };
  const std::string short_row = message_of(R"(
stages:
  body: {type: sim.path_follower, params: {waypoints: [[0, 0, 1], [2, 0]]}}
)");
  INFO(short_row);
  CHECK_THAT(short_row, Catch::Contains("waypoints") && Catch::Contains("row 1"));
  const std::string no_yaw = message_of(R"(
stages:
  body: {type: sim.path_follower, params: {waypoints: [[0, 0, 1], [2, 0, 1]], yaw: waypoints}}
)");
  INFO(no_yaw);
  CHECK_THAT(no_yaw, Catch::Contains("yaw"));
  const std::string missing = message_of(R"(
stages:
  body: {type: sim.path_follower}
)");
  INFO(missing);
  CHECK_THAT(missing, Catch::Contains("waypoints"));
}
