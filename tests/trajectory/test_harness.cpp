// plan.richter through the stage runner: a smooth trajectory from the first to the last
// waypoint, starting at the tick's time.
#include <catch2/catch.hpp>

#include "augplan/messages.hpp"
#include "augplan/testing/stage_runner.hpp"

using namespace augplan;
using augplan::testing::StageRunner;
using augplan::testing::StageSetup;

TEST_CASE("harness: plan.richter smooths a path into a trajectory", "[trajectory][harness]") {
  StageRunner richter(StageSetup("plan.richter"));
  Path path;
  path.status = PlanStatus::Success;  // a planner says so (the default is Unknown)
  path.waypoints = {{0, 0, 1}, {2, 0, 1}, {2, 2, 1}};
  path.goal_id = 4;
  richter.feed("path", path);
  richter.tick(0.7);
  const auto t = richter.output<Trajectory>("trajectory");
  REQUIRE(t);
  CHECK(t->status == PlanStatus::Success);
  CHECK(t->goal_id == 4);
  CHECK(t->t_start == 0.7);
  REQUIRE(t->duration() > 0);
  CHECK(t->evaluate(0).isApprox(Eigen::Vector3d(0, 0, 1)));
  CHECK((t->evaluate(t->duration()) - Eigen::Vector3d(2, 2, 1)).norm() < 1e-6);
  CHECK(t->evaluate(0, 1).norm() < 1e-6);                // starts at rest
  CHECK(t->evaluate(t->duration(), 1).norm() < 1e-6);    // and stops
  CHECK(richter.metric("duration").value() == Approx(t->duration()));
}
