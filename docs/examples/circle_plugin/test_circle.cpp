// Harness tests of the tutorial plugins: each stage is run by augplan::testing::StageRunner,
// the runtime's own validation and scheduling, without a pipeline file.
// [doc:test]
#define CATCH_CONFIG_MAIN  // Catch2 v2: this file provides main()
#include <augplan/diagnostics.hpp>
#include <augplan/messages.hpp>
#include <augplan/ports.hpp>
#include <augplan/testing/stage_runner.hpp>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "circle_lap.hpp"

using augplan::testing::StageRunner;
using augplan::testing::StageSetup;
using circle_example::CircleLap;

// The same handles the plugins declare (a handle is only a name and a type).
constexpr augplan::Input<augplan::Pose> kPoseIn{"pose"};
constexpr augplan::Output<augplan::Pose> kPoseOut{"pose"};
constexpr augplan::Output<CircleLap> kLapOut{"lap"};
constexpr augplan::Input<CircleLap> kLapIn{"lap"};

TEST_CASE("circle_path starts on the x axis and moves at the given speed") {
  StageRunner runner(StageSetup("example.circle_path").plugin_path(CIRCLE_PLUGIN_DIR)
                         .param("radius", 2.0).param("speed", 1.0).param("height", 1.2));
  runner.tick();  // tick 0 at t = 0
  auto pose = runner.output(kPoseOut);
  REQUIRE(pose);
  CHECK(pose->T_parent_child.translation().isApprox(Eigen::Vector3d(2.0, 0.0, 1.2)));
  runner.tick();  // t = dt = 0.1 s (the default clock): 0.1 m of arc, 0.05 rad
  CHECK(runner.output(kPoseOut)->T_parent_child.translation().y() == Approx(2.0 * std::sin(0.05)));
}

TEST_CASE("a radius out of range is refused before the stage exists") {
  CHECK_THROWS_AS(StageRunner(StageSetup("example.circle_path").plugin_path(CIRCLE_PLUGIN_DIR)
                                  .param("radius", 0.0)),
                  augplan::ConfigError);
}

TEST_CASE("lap_counter emits one CircleLap per turn") {
  StageRunner runner(StageSetup("example.lap_counter").plugin_path(CIRCLE_PLUGIN_DIR));
  for (int k = 0; k <= 8; ++k) {  // eight eighths of a turn, one per tick (dt = 0.1 s)
    augplan::Pose pose;
    const double a = k * std::numbers::pi / 4;
    pose.T_parent_child.translation() = Eigen::Vector3d(3 * std::cos(a), 3 * std::sin(a), 1);
    runner.feed(kPoseIn, pose);
    runner.tick();
    if (k < 8) CHECK_FALSE(runner.output(kLapOut));
  }
  auto lap = runner.output(kLapOut);
  REQUIRE(lap);
  CHECK(lap->lap == 1);
  CHECK(lap->duration == Approx(0.8));  // from tick 0 to tick 8
}

TEST_CASE("lap_report averages the laps it was fed") {
  StageRunner runner(StageSetup("example.lap_report").plugin_path(CIRCLE_PLUGIN_DIR));
  CHECK_FALSE(runner.tick().ran);  // no lap fed: the stage is not called
  for (double duration : {25.2, 25.1}) {
    CircleLap lap;
    lap.lap = static_cast<int>(runner.outputs<augplan::Metrics>("metrics").size()) + 1;
    lap.duration = duration;
    runner.feed(kLapIn, lap);
    CHECK(runner.tick().ran);
  }
  CHECK(runner.metric("lap_s") == Approx(25.1));
  runner.finish();  // Stage::finish(): the summary of ctx.report()
  CHECK(runner.metric("laps") == 2);
  CHECK(runner.metric("mean_lap_s") == Approx(25.15));
}
// [doc:end]
