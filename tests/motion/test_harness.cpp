// sim.path_follower through the stage runner, ticked at chosen times: the body is where the
// constant-speed path puts it, and the stream ends at the last waypoint.
#include <catch2/catch.hpp>

#include "augplan/messages.hpp"
#include "augplan/testing/stage_runner.hpp"

using namespace augplan;
using augplan::testing::StageRunner;
using augplan::testing::StageSetup;

TEST_CASE("harness: sim.path_follower follows its waypoints in time", "[motion][harness]") {
  StageRunner body(StageSetup("sim.path_follower").param("waypoints", {{0, 0, 1}, {2, 0, 1}, {2, 1, 1}}).param("speed", 2.0));
  body.tick(0.25);
  CHECK(body.output<VehicleState>("state")->position.isApprox(Eigen::Vector3d(0.5, 0, 1)));
  CHECK(body.output<VehicleState>("state")->velocity.isApprox(Eigen::Vector3d(2, 0, 0)));
  CHECK(body.output<Pose>("pose")->T_parent_child.translation().isApprox(Eigen::Vector3d(0.5, 0, 1)));
  CHECK(body.output<Pose>("pose")->stamp == 0.25);
  body.tick(1.25);  // 2.5 m along: half way up the second leg
  CHECK(body.output<VehicleState>("state")->position.isApprox(Eigen::Vector3d(2, 0.5, 1)));
  CHECK_FALSE(body.ended());
  body.tick(1.5);
  CHECK(body.output<VehicleState>("state")->position.isApprox(Eigen::Vector3d(2, 1, 1)));
  CHECK(body.ended());
  CHECK_FALSE(body.tick(1.6).ran);  // never called again
}
