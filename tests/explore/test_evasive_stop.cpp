// The swerving stop (ExplorerOptions::evasive_stop): it leaves the straight stop alone where
// that one is safe, moves the rest point away from a surface the straight stop would come too
// close to, within its acceleration bound, and the explorer makes a stop the map has since made
// unsafe again from the current state.
#include <catch2/catch.hpp>

#include "analytic_map.hpp"
#include "replan_helpers.hpp"
#include "augplan/explore/local_explorer.hpp"

using namespace augplan;
using namespace augplan::explore;
using namespace explore_test;

namespace {

double smallest_distance_after_start(const AnalyticMap& map, const Trajectory& t) {
  double d = 1e9;
  for (double tau = 0.01; tau <= t.duration() + 1e-9; tau += 0.01) d = std::min(d, map.distance(t.evaluate(tau, 0))->distance);
  return d;
}

double peak_acceleration(const Trajectory& t) {
  double a = 0;
  for (double tau = 0; tau <= t.duration() + 1e-9; tau += 0.005) a = std::max(a, t.evaluate(tau, 2).norm());
  return a;
}

VehicleState moving(const Eigen::Vector3d& p, const Eigen::Vector3d& v) {
  VehicleState s = at_rest(p);
  s.velocity = v;
  return s;
}

}  // namespace

TEST_CASE("evasive stop: the straight stop where it keeps the radius", "[explore]") {
  const AnalyticMap open(box(-5, -5, 0, 5, 5, 3), {});
  const VehicleState s = moving({0, 0, 1.5}, {1, 0.3, 0});
  const Trajectory straight = stop_trajectory(s, 1.0, 2.0);
  const Trajectory e = evasive_stop_trajectory(open, s, 1.0, 2.0, 0.5, 0.05);
  REQUIRE(e.segments.size() == 1);
  CHECK(e.segments[0].coefficients == straight.segments[0].coefficients);
  CHECK(e.detail == straight.detail);
  CHECK(e.status == PlanStatus::NoPath);
}

TEST_CASE("evasive stop: swerves away from a wall the straight stop comes too close to", "[explore]") {
  // A wall along the flight at y = 0.6; the vehicle drifts toward it at 0.3 m/s.
  const AnalyticMap side(box(-5, -5, 0, 5, 0.6, 3), {});
  const VehicleState s = moving({0, 0, 1.5}, {1, 0.3, 0});
  const Trajectory straight = stop_trajectory(s, 1.0, 2.0);
  // The straight stop rests |v| T / 2 = 0.75 |v| (1, 0.3) ahead (|v| = 1.044): 0.365 m from the wall.
  CHECK(smallest_distance_after_start(side, straight) == Approx(0.6 - 0.75 * std::sqrt(1.09) * 0.3).margin(1e-3));
  const Trajectory e = evasive_stop_trajectory(side, s, 1.0, 2.0, 0.5, 0.05);
  CHECK(e.detail == "no safe trajectory: stopping, swerving");
  CHECK(e.status == PlanStatus::NoPath);
  CHECK(e.t_start == 2.0);
  CHECK(e.duration() == Approx(straight.duration()));
  // It starts from the state and ends at rest, and it keeps the radius all the way.
  CHECK(e.evaluate(0, 0).isApprox(s.position, 1e-12));
  CHECK(e.evaluate(0, 1).isApprox(s.velocity, 1e-12));
  CHECK(e.evaluate(e.duration(), 1).norm() < 1e-9);
  CHECK(e.evaluate(e.duration(), 2).norm() < 1e-9);
  CHECK(smallest_distance_after_start(side, e) > 0.5);
  CHECK(e.evaluate(e.duration(), 0).y() < straight.evaluate(straight.duration(), 0).y() - 0.2);
  CHECK(e.evaluate(e.duration(), 0).z() == Approx(1.5));  // horizontal offsets only
  // The straight stop's deceleration plus a sideways rest-to-rest move of at most a_max.
  CHECK(peak_acceleration(e) <= 2.0 + 1e-6);
  // Deterministic.
  const Trajectory again = evasive_stop_trajectory(side, s, 1.0, 2.0, 0.5, 0.05);
  CHECK(again.segments[0].coefficients == e.segments[0].coefficients);
}

TEST_CASE("evasive stop: a wall ahead is met by a shorter stop, and where nothing is better the straight one stays", "[explore]") {
  const AnalyticMap ahead(box(-5, -5, 0, 1.0, 5, 3), {});
  const VehicleState s = moving({0, 0, 1.5}, {1, 0, 0});
  const Trajectory straight = stop_trajectory(s, 1.0, 0.0);
  CHECK(smallest_distance_after_start(ahead, straight) == Approx(0.25).margin(1e-3));
  const Trajectory e = evasive_stop_trajectory(ahead, s, 1.0, 0.0, 0.5, 0.05);
  // The rest point pulled back by the largest offset, a_max T^2 / 5.774 with T = 1.5 s.
  CHECK(e.evaluate(e.duration(), 0).x() == Approx(0.75 - 2.25 / 5.774).margin(1e-9));
  CHECK(e.evaluate(e.duration(), 0).y() == Approx(0.0).margin(1e-9));
  CHECK(peak_acceleration(e) <= 2.0 + 1e-6);
  // Boxed in on every side at rest: no offset helps, the straight (hover) stop stays.
  const AnalyticMap cell(box(-0.4, -0.4, 1.1, 0.4, 0.4, 1.9), {});
  const Trajectory hover = evasive_stop_trajectory(cell, at_rest({0, 0, 1.5}), 1.0, 0.0, 0.5, 0.05);
  CHECK(hover.detail == "no safe trajectory: stopping");
  CHECK(hover.evaluate(hover.duration(), 0).isApprox(Eigen::Vector3d(0, 0, 1.5), 1e-12));
}

TEST_CASE("evasive_stop: a stop being flown is made again when the map makes it unsafe", "[explore]") {
  for (const bool evasive : {false, true}) {
    CAPTURE(evasive);
    ExplorerOptions o = greedy();
    o.evasive_stop = evasive;
    LocalExplorer ex(o, 1);
    // As in test_local_explorer.cpp: a plan in the open, flown to x = 1 m, then a map in which
    // nothing is safe (a tube ending 0.2 m past the plan's end): a stop.
    const ReplanResult plan = ex.replan(open_side_room(), 0.0, at_rest({0, 0, 1.5}), {10, 0, 1.5}, 0);
    REQUIRE(plan.outcome == ReplanOutcome::Planned);
    double t0 = 0.0;
    while (plan.trajectory->evaluate(t0, 0).x() < 1.0) t0 += 0.01;
    const AnalyticMap tube(box(-0.5, -0.55, 0.95, 2.2, 0.55, 2.05), {});
    const ReplanResult first = ex.replan(tube, t0, on(*plan.trajectory, t0), {10, 0, 1.5}, 0);
    REQUIRE(first.outcome == ReplanOutcome::Stopped);
    REQUIRE(first.trajectory);
    const Trajectory S = *first.trajectory;
    // Still safe in the same map: flown on, nothing new sent, whichever the option.
    const ReplanResult kept = ex.replan(tube, t0 + 0.1, on(S, 0.1), {10, 0, 1.5}, 0);
    CHECK(kept.outcome == ReplanOutcome::Stopped);
    CHECK_FALSE(kept.trajectory);
    // The map now ends 0.2 m past the stop's rest point: what is left of the stop is unsafe.
    const double rest_x = S.evaluate(S.duration(), 0).x();
    const AnalyticMap shorter(box(-0.5, -0.55, 0.95, rest_x + 0.2, 0.55, 2.05), {});
    const VehicleState now = on(S, 0.2);
    const ReplanResult next = ex.replan(shorter, t0 + 0.2, now, {10, 0, 1.5}, 0);
    CHECK(next.outcome == ReplanOutcome::Stopped);
    if (!evasive) {
      CHECK_FALSE(next.trajectory);  // the straight stop is flown to rest regardless
      continue;
    }
    REQUIRE(next.trajectory);
    CHECK(next.trajectory->t_start == t0 + 0.2);
    CHECK(next.trajectory->evaluate(0, 0).isApprox(now.position, 1e-12));
    CHECK(next.trajectory->evaluate(0, 1).isApprox(now.velocity, 1e-12));
    // Made from here, it rests short of where the first stop would have, and leaves more room
    // than a straight stop from here.
    CHECK(next.trajectory->evaluate(next.trajectory->duration(), 0).x() < rest_x - 0.05);
    CHECK(smallest_distance_after_start(shorter, *next.trajectory) >
          smallest_distance_after_start(shorter, stop_trajectory(now, 1.0, t0 + 0.2)) + 0.01);
  }
}
