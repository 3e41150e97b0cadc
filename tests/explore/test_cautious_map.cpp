// The cautious view of uncertain surfaces (cautious_map.hpp) and plan.local_explorer's use of it
// (ExplorerOptions::uncertainty_scales): plans bend away from uncertain surfaces, and a plan that
// passes only in the map's own distances is still flown (flagged uncertain).
#include <catch2/catch.hpp>

#include "analytic_map.hpp"
#include "replan_helpers.hpp"
#include "augplan/explore/cautious_map.hpp"
#include "augplan/explore/local_explorer.hpp"

using namespace augplan;
using namespace augplan::explore;
using namespace explore_test;

namespace {

/// greedy() with the radius these cases are built for.
ExplorerOptions greedy_04() {
  ExplorerOptions o = greedy();
  o.loco.collision_radius = 0.4;
  return o;
}

/// A corridor 1.2 m wide along x (y in [-0.6, 0.6]), 3 m high, open at both ends onto unknown
/// space; its side walls report Laplace scale `b` (the floor and ceiling none).
AnalyticMap corridor(double b) {
  AnalyticMap m(box(-3, -0.6, 0, 3, 0.6, 3), {});
  m.set_scale(box(-3, 0.55, 0, 3, 0.65, 3), b);
  m.set_scale(box(-3, -0.65, 0, 3, -0.55, 3), b);
  return m;
}

}  // namespace

TEST_CASE("cautious view: distances to scaled surfaces shrink by k b, others stay", "[explore][cautious]") {
  AnalyticMap room = open_side_room();                            // walls at x = +-3, y = -3
  room.set_scale(box(2.95, -3, 0, 3.05, 3, 3), 0.1);              // the wall at x = 3: b = 0.1 m
  const CautiousMap view(room, 2.0);
  // 1 m from the scaled wall (its nearest surface): 1 - 2 * 0.1.
  const Eigen::Vector3d near_scaled(2.0, 0.0, 1.5);
  REQUIRE(room.distance(near_scaled)->distance == Approx(1.0));
  CHECK(view.distance(near_scaled)->distance == Approx(0.8).margin(1e-6));
  CHECK(view.distance(near_scaled)->gradient.isApprox(room.distance(near_scaled)->gradient));
  // Nearest to the unscaled wall at x = -3: unchanged.
  const Eigen::Vector3d near_plain(-2.0, 0.0, 1.5);
  CHECK(view.distance(near_plain)->distance == room.distance(near_plain)->distance);
  // Unknown space stays without distance; inside an obstacle nothing moves.
  CHECK_FALSE(view.distance({0.0, 4.0, 1.5}));
  CHECK(view.distance({3.1, 0.0, 1.5})->distance == room.distance({3.1, 0.0, 1.5})->distance);
  // k = 0 is the map.
  CHECK(CautiousMap(room, 0.0).distance(near_scaled)->distance == room.distance(near_scaled)->distance);
  // Every other query is the map's.
  CHECK(view.state(near_scaled) == room.state(near_scaled));
  CHECK(view.surface_scale({3.0, 0.0, 1.5}) == 0.1);
}

TEST_CASE("explorer with uncertainty_scales bends its plan away from uncertain surfaces, same candidate",
          "[explore][cautious]") {
  AnalyticMap room = open_side_room();  // wall at x = 3
  // Along the wall, 0.7 m from it (radius 0.4 m; loco's potential reaches 0.9 m).
  const Eigen::Vector3d start(2.3, -1.0, 1.5), goal(2.3, 0.8, 1.5);
  ExplorerOptions o = greedy_04();
  o.uncertainty_scales = 1.0;
  // Without scales the view is the map: the same plan as with the option off.
  LocalExplorer off(greedy_04(), 1), on(o, 1);
  const ReplanResult a = off.replan(room, 0.0, at_rest(start), goal, 1);
  const ReplanResult a1 = on.replan(room, 0.0, at_rest(start), goal, 1);
  REQUIRE(a.outcome == ReplanOutcome::Planned);
  CHECK(a.chosen->kind == CandidateKind::Goal);
  REQUIRE(a1.outcome == ReplanOutcome::Planned);
  CHECK_FALSE(a1.uncertain);
  CHECK(a1.trajectory->segments[0].coefficients == a.trajectory->segments[0].coefficients);

  // The wall is uncertain by b = 0.25 m: the same goal, by a plan that bends away from the wall.
  room.set_scale(box(2.95, -3, 0, 3.05, 3, 3), 0.25);
  LocalExplorer careful(o, 1);
  const ReplanResult b = careful.replan(room, 0.0, at_rest(start), goal, 1);
  REQUIRE(b.outcome == ReplanOutcome::Planned);
  CHECK(b.chosen->kind == CandidateKind::Goal);
  const auto farthest_x = [](const Trajectory& t) {
    double x = -1e9;
    for (double tau = 0; tau <= t.duration(); tau += 0.05) x = std::max(x, t.evaluate(tau, 0).x());
    return x;
  };
  const auto midway_x = [](const Trajectory& t) { return t.evaluate(0.5 * t.duration(), 0).x(); };
  CHECK(midway_x(*b.trajectory) < midway_x(*a.trajectory) - 0.02);
  CHECK(farthest_x(*b.trajectory) <= farthest_x(*a.trajectory) + 1e-9);
}

TEST_CASE("explorer with uncertainty_scales flies in the map's distances where caution blocks the plan",
          "[explore][cautious]") {
  // Near the centre of the corridor: 0.55 m from the nearer wall, 0.55 - 0.3 = 0.25 m from where
  // it may be. (Off the centre line, where the distance has no gradient to find the surface by.)
  const Eigen::Vector3d start(-2, 0.05, 1.5), goal(10, 0.05, 1.5);
  ExplorerOptions o = greedy_04();
  o.uncertainty_scales = 1.0;
  LocalExplorer ex(o, 3);
  const AnalyticMap uncertain = corridor(0.3);
  const ReplanResult r = ex.replan(uncertain, 0.0, at_rest(start), goal, 0);
  REQUIRE(r.outcome == ReplanOutcome::Planned);
  CHECK(r.uncertain);
  CHECK(remaining_collision_free(uncertain, *r.trajectory, 0.0, 0.4, 0.05));
  CHECK_FALSE(remaining_collision_free(CautiousMap(uncertain, 1.0), *r.trajectory, 0.0, 0.4, 0.05));
  CHECK(r.trajectory->evaluate(r.trajectory->duration(), 0).x() > start.x() + 0.5);  // progress

  // Certain walls (b = 0.05: 0.55 m > 0.4 m): the cautious plan passes, nothing is uncertain.
  LocalExplorer ex2(o, 3);
  const ReplanResult certain = ex2.replan(corridor(0.05), 0.0, at_rest(start), goal, 0);
  REQUIRE(certain.outcome == ReplanOutcome::Planned);
  CHECK_FALSE(certain.uncertain);

  o.uncertainty_scales = -1.0;
  CHECK_THROWS_WITH(LocalExplorer(o, 1), Catch::Contains("uncertainty_scales"));
}

TEST_CASE("explorer with uncertain_v_max flies an uncertain plan slower, a certain one at full speed",
          "[explore][cautious]") {
  const Eigen::Vector3d start(-2, 0.05, 1.5), goal(10, 0.05, 1.5);
  auto peak_speed = [](const Trajectory& t) {
    double v = 0;
    for (double tau = 0; tau <= t.duration(); tau += 0.02) v = std::max(v, t.evaluate(tau, 1).norm());
    return v;
  };
  ExplorerOptions o = greedy_04();
  o.uncertainty_scales = 1.0;
  ExplorerOptions slow = o;
  slow.uncertain_v_max = 0.4;
  const AnalyticMap uncertain = corridor(0.3), certain = corridor(0.05);
  const ReplanResult fast = LocalExplorer(o, 3).replan(uncertain, 0.0, at_rest(start), goal, 0);
  const ReplanResult slowed = LocalExplorer(slow, 3).replan(uncertain, 0.0, at_rest(start), goal, 0);
  REQUIRE(fast.outcome == ReplanOutcome::Planned);
  REQUIRE(slowed.outcome == ReplanOutcome::Planned);
  CHECK(slowed.uncertain);
  INFO("peak speed " << peak_speed(*fast.trajectory) << " -> " << peak_speed(*slowed.trajectory));
  CHECK(peak_speed(*fast.trajectory) > 0.7);
  CHECK(peak_speed(*slowed.trajectory) < 0.5);
  // The same way, more slowly: it ends where the fast plan ends, later, and passes the map's check.
  CHECK((slowed.trajectory->evaluate(slowed.trajectory->duration(), 0) -
         fast.trajectory->evaluate(fast.trajectory->duration(), 0)).norm() < 1e-6);
  CHECK(slowed.trajectory->duration() > 1.5 * fast.trajectory->duration());
  CHECK(remaining_collision_free(uncertain, *slowed.trajectory, 0.0, 0.4, 0.05));
  // Certain walls: nothing is uncertain, the plan is the one without the option.
  const ReplanResult a = LocalExplorer(o, 3).replan(certain, 0.0, at_rest(start), goal, 0);
  const ReplanResult b = LocalExplorer(slow, 3).replan(certain, 0.0, at_rest(start), goal, 0);
  REQUIRE(a.trajectory);
  REQUIRE(b.trajectory);
  CHECK_FALSE(b.uncertain);
  CHECK(a.trajectory->duration() == b.trajectory->duration());
  CHECK(a.trajectory->evaluate(0.5, 0) == b.trajectory->evaluate(0.5, 0));
  slow.uncertain_v_max = -1.0;
  CHECK_THROWS_WITH(LocalExplorer(slow, 1), Catch::Contains("uncertain_v_max"));
}
