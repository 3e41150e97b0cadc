// plan.mission through the stage runner in a closed loop the test closes by hand: the next goal
// is issued only when the fed vehicle state reaches the current one.
#include <catch2/catch.hpp>

#include "augplan/messages.hpp"
#include "augplan/testing/stage_runner.hpp"

using namespace augplan;
using augplan::testing::StageRunner;
using augplan::testing::StageSetup;

namespace {
VehicleState at(double x) {
  VehicleState s;
  s.position = {x, 0, 1};
  return s;
}
}  // namespace

TEST_CASE("harness: plan.mission issues goals as the vehicle reaches them", "[eval_planning][harness]") {
  StageRunner mission(StageSetup("plan.mission").param("start", {0, 0, 1}).param("goals", {{1, 0, 1}, {2, 0, 1}})
                          .param("tolerance", 0.2).param("mode", "sequence").unconnected("world"));
  mission.tick();
  REQUIRE(mission.output<VehicleState>("start"));
  CHECK(mission.output<VehicleState>("start")->position == Eigen::Vector3d(0, 0, 1));
  REQUIRE(mission.output<Goal>("goal"));
  CHECK(mission.output<Goal>("goal")->id == 0);
  CHECK(mission.output<Goal>("goal")->position == Eigen::Vector3d(1, 0, 1));
  CHECK(mission.output<Goal>("goal")->tolerance == 0.2);

  mission.feed("state", at(0.5));  // latched: held until the next state
  mission.tick();
  CHECK_FALSE(mission.output<Goal>("goal"));
  CHECK_FALSE(mission.output<VehicleState>("start"));  // emitted once
  mission.tick();
  CHECK_FALSE(mission.output<Goal>("goal"));

  mission.feed("state", at(0.9));
  mission.tick();
  REQUIRE(mission.output<Goal>("goal"));
  CHECK(mission.output<Goal>("goal")->id == 1);

  mission.feed("state", at(1.95));
  mission.tick();
  CHECK(mission.ended());  // last goal reached
  CHECK(mission.outputs<Goal>("goal").size() == 2);
}

namespace {
std::string label_of(const Metrics& m, const std::string& key) {
  for (const auto& [k, v] : m.labels)
    if (k == key) return v;
  return "(none)";
}
}  // namespace

TEST_CASE("harness: eval.planning fails a path whose planner left its status Unknown", "[eval_planning][harness]") {
  StageRunner judge(StageSetup("eval.planning").unconnected("trajectory").unconnected("state"));
  Goal goal;
  goal.id = 3;
  goal.position = {2, 0, 1};
  judge.feed("goal", goal);
  Path path;  // status not set: the default PlanStatus::Unknown
  path.goal_id = 3;
  path.waypoints = {{0, 0, 1}, {2, 0, 1}};
  judge.feed("path", path);
  judge.tick();
  auto rec = judge.output<Metrics>("metrics");
  REQUIRE(rec);
  CHECK(rec->value("success") == 0.0);
  CHECK(label_of(*rec, "failure") == "status_not_set");
  CHECK(label_of(*rec, "status") == "unknown");
  CHECK(label_of(*rec, "detail") == "status not set by the planner");

  path.status = PlanStatus::Success;  // the same path, said to be a success, is one
  judge.feed("path", path);
  judge.tick();
  rec = judge.output<Metrics>("metrics");
  REQUIRE(rec);
  CHECK(rec->value("success") == 1.0);
  CHECK(label_of(*rec, "failure") == "none");
}
