// The re-planning loop on analytic maps: planning with loco, the goal shortcut, the fallback
// (keep the previous safe trajectory, then stop), the stop trajectory and option checks.
#include <catch2/catch.hpp>

#include "analytic_map.hpp"
#include "replan_helpers.hpp"
#include "augplan/explore/local_explorer.hpp"

using namespace augplan;
using namespace augplan::explore;
using namespace explore_test;

TEST_CASE("explorer plans a collision-free loco trajectory toward the best candidate", "[explore]") {
  const AnalyticMap map = open_side_room();
  LocalExplorer ex(greedy(), 1);
  const ReplanResult r = ex.replan(map, 4.0, at_rest({0, 0, 1.5}), {10, 0, 1.5}, 7);
  REQUIRE(r.outcome == ReplanOutcome::Planned);
  REQUIRE(r.trajectory);
  REQUIRE(r.chosen);
  CHECK(r.chosen->kind == CandidateKind::Direct);
  CHECK(r.attempts == 1);
  CHECK(r.trajectory->t_start == 4.0);
  CHECK(r.trajectory->goal_id == 7);
  CHECK(r.trajectory->status == PlanStatus::Success);
  CHECK(r.trajectory->segments.size() == 3);
  CHECK(r.trajectory->evaluate(0, 0).isApprox(Eigen::Vector3d(0, 0, 1.5), 1e-9));
  CHECK((r.trajectory->evaluate(r.trajectory->duration(), 0) - Eigen::Vector3d(2, 0, 1.5)).norm() < 1e-3);
  CHECK(r.trajectory->evaluate(r.trajectory->duration(), 1).norm() < 1e-6);
  CHECK(remaining_collision_free(map, *r.trajectory, 0.0, 0.5, 0.05));
  CHECK_FALSE(remaining_collision_free(map, *r.trajectory, 0.0, 1.01, 0.05));  // ends 1 m from x = 3
  CHECK(ex.current() == r.trajectory);
}

TEST_CASE("explorer goes straight for a known free goal within the horizon, reached stops planning", "[explore]") {
  const AnalyticMap map = open_side_room();
  ExplorerOptions o;
  o.selection.w_gain = 10.0;
  LocalExplorer ex(o, 1);
  const Eigen::Vector3d goal(1.5, 0.5, 1.5);
  const ReplanResult r = ex.replan(map, 0.0, at_rest({0, 0, 1.5}), goal, 0);
  REQUIRE(r.outcome == ReplanOutcome::Planned);
  CHECK(r.chosen->kind == CandidateKind::Goal);
  CHECK((r.trajectory->evaluate(r.trajectory->duration(), 0) - goal).norm() < 1e-3);
  const ReplanResult done = ex.replan(map, 5.0, at_rest(goal + Eigen::Vector3d(0.1, 0, 0)), goal, 0);
  CHECK(done.outcome == ReplanOutcome::Reached);
  CHECK_FALSE(done.trajectory);
}

TEST_CASE("fallback keeps the previous trajectory while safe, then stops", "[explore]") {
  const AnalyticMap room = open_side_room();
  LocalExplorer ex(greedy(), 1);
  const ReplanResult first = ex.replan(room, 0.0, at_rest({0, 0, 1.5}), {10, 0, 1.5}, 0);
  REQUIRE(first.outcome == ReplanOutcome::Planned);
  const auto T1 = first.trajectory;
  // Fly it until x = 1 m.
  double tau = 0.0;
  while (T1->evaluate(tau, 0).x() < 1.0) tau += 0.01;
  const VehicleState mid = on(*T1, tau);
  REQUIRE(mid.velocity.x() > 0.3);

  // New map: only a 1.1 m tube along the trajectory to x = 2.5 is known free. No candidate has
  // the 0.5 m clearance (default radius) and a straight line to it, but the rest of T1 keeps 0.55 m.
  const AnalyticMap tube(box(-0.5, -0.55, 0.95, 2.5, 0.55, 2.05), {});
  const ReplanResult kept = ex.replan(tube, tau, mid, {10, 0, 1.5}, 0);
  CHECK(kept.outcome == ReplanOutcome::Kept);
  CHECK_FALSE(kept.trajectory);
  CHECK(ex.current() == T1);

  // Shorter tube: T1 now ends 0.2 m from unknown space, so it is unsafe: brake.
  const AnalyticMap short_tube(box(-0.5, -0.55, 0.95, 2.2, 0.55, 2.05), {});
  const ReplanResult stop = ex.replan(short_tube, tau, mid, {10, 0, 1.5}, 3);
  REQUIRE(stop.outcome == ReplanOutcome::Stopped);
  REQUIRE(stop.trajectory);
  const Trajectory& S = *stop.trajectory;
  CHECK(S.status == PlanStatus::NoPath);
  CHECK(S.goal_id == 3);
  CHECK(S.t_start == tau);
  CHECK(S.evaluate(0, 0).isApprox(mid.position, 1e-9));
  CHECK(S.evaluate(0, 1).isApprox(mid.velocity, 1e-9));
  CHECK(S.evaluate(S.duration(), 1).norm() < 1e-9);
  CHECK(S.evaluate(S.duration(), 2).norm() < 1e-9);
  const double T = 1.5 * mid.velocity.norm() / 1.0;  // default a_max = 1 m/s^2
  CHECK(S.duration() == Approx(T));
  CHECK(S.evaluate(S.duration(), 0).isApprox(mid.position + 0.5 * T * mid.velocity, 1e-9));
  // Peak deceleration stays at about a_max.
  double a_peak = 0;
  for (double t = 0; t <= T; t += 0.01) a_peak = std::max(a_peak, S.evaluate(t, 2).norm());
  CHECK(a_peak < 1.0 + mid.acceleration.norm() + 1e-6);
  // While the stop is flown nothing new is sent.
  const ReplanResult again = ex.replan(short_tube, tau + 0.25, on(S, 0.25), {10, 0, 1.5}, 3);
  CHECK(again.outcome == ReplanOutcome::Stopped);
  CHECK_FALSE(again.trajectory);
}

TEST_CASE("stop trajectory: smooth braking at a_max to rest at the known distance", "[explore]") {
  VehicleState s;
  s.position = Eigen::Vector3d(1, 2, 1.5);
  s.velocity = Eigen::Vector3d(0, 0.8, 0);
  const Trajectory S = stop_trajectory(s, 2.0, 10.0);
  // T = 1.5 * 0.8 / 2 = 0.6 s, rest after v0 T / 2 = 0.24 m; v = v0 (1 - 3 u^2 + 2 u^3) has
  // its peak deceleration 1.5 v0 / T = a_max at T / 2.
  CHECK(S.t_start == 10.0);
  CHECK(S.duration() == Approx(0.6));
  CHECK(S.evaluate(0.6, 0).isApprox(Eigen::Vector3d(1, 2.24, 1.5), 1e-12));
  CHECK(S.evaluate(0.3, 2).isApprox(Eigen::Vector3d(0, -2.0, 0), 1e-9));
  CHECK(S.evaluate(0.3, 1).y() == Approx(0.4));
  double a_peak = 0;
  for (double t = 0; t <= 0.6; t += 0.005) a_peak = std::max(a_peak, S.evaluate(t, 2).norm());
  CHECK(a_peak == Approx(2.0).epsilon(1e-6));
}

TEST_CASE("boxed in from rest: a hover trajectory with status NoPath", "[explore]") {
  const AnalyticMap cell(box(-0.55, -0.55, 0.95, 0.55, 0.55, 2.05), {});
  LocalExplorer ex(ExplorerOptions{}, 1);
  const ReplanResult r = ex.replan(cell, 2.0, at_rest({0, 0, 1.5}), {5, 0, 1.5}, 0);
  CHECK(r.n_candidates == 0);
  REQUIRE(r.outcome == ReplanOutcome::Stopped);
  REQUIRE(r.trajectory);
  CHECK(r.trajectory->status == PlanStatus::NoPath);
  CHECK(r.trajectory->duration() == Approx(0.25));
  for (double t : {0.0, 0.1, 0.25}) CHECK(r.trajectory->evaluate(t, 0).isApprox(Eigen::Vector3d(0, 0, 1.5), 1e-12));
}

TEST_CASE("explorer re-plans are deterministic by seed", "[explore]") {
  const AnalyticMap map = open_side_room();
  auto plan = [&](std::uint64_t seed) {
    LocalExplorer ex(ExplorerOptions{}, seed);
    std::vector<Eigen::Vector3d> ends;
    VehicleState s = at_rest({0, 0, 1.5});
    for (int k = 0; k < 3; ++k) {
      const ReplanResult r = ex.replan(map, 0.25 * k, s, {2, 6, 1.5}, 0);
      REQUIRE(r.trajectory);
      ends.push_back(r.trajectory->evaluate(r.trajectory->duration(), 0));
      s = on(*r.trajectory, 0.25);
    }
    return ends;
  };
  CHECK(plan(4) == plan(4));
}

TEST_CASE("bad explorer options are rejected naming the parameter", "[explore]") {
  auto message = [](ExplorerOptions o) -> std::string {
    try {
      LocalExplorer ex(o, 0);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  ExplorerOptions a;
  a.selection.horizon = 0.4;  // below min_step 0.5
  CHECK_THAT(message(a), Catch::StartsWith("horizon:"));
  ExplorerOptions b;
  b.loco.v_max = 0;
  CHECK_THAT(message(b), Catch::StartsWith("v_max:"));
  ExplorerOptions c;
  c.selection.n_random = -1;
  CHECK_THAT(message(c), Catch::StartsWith("n_candidates:"));
  ExplorerOptions d;
  d.max_attempts = 0;
  CHECK_THAT(message(d), Catch::StartsWith("max_attempts:"));
  CHECK(message(ExplorerOptions{}).empty());
}

TEST_CASE("safety_margin widens the hard checks but not loco's radius", "[explore]") {
  const AnalyticMap map = open_side_room();  // wall at x = 3
  const Eigen::Vector3d start(1, 0, 1.5), goal(2.4, 0, 1.5);  // the goal is 0.6 m from the wall
  ExplorerOptions o = greedy();
  o.loco.collision_radius = 0.4;
  LocalExplorer plain(o, 1);
  const ReplanResult a = plain.replan(map, 0.0, at_rest(start), goal, 1);
  REQUIRE(a.outcome == ReplanOutcome::Planned);
  CHECK(a.chosen->kind == CandidateKind::Goal);

  o.safety_margin = 0.3;  // 0.7 m needed: the goal is no longer a valid candidate
  LocalExplorer careful(o, 1);
  const ReplanResult b = careful.replan(map, 0.0, at_rest(start), goal, 1);
  REQUIRE(b.outcome == ReplanOutcome::Planned);
  CHECK(b.chosen->kind != CandidateKind::Goal);
  CHECK(b.chosen->clearance > 0.7);
  CHECK(remaining_collision_free(map, *b.trajectory, 0.0, 0.7, 0.05));
  CHECK(b.chosen->progress > 0.0);  // still toward the goal

  o.safety_margin = -0.1;
  CHECK_THROWS_WITH(LocalExplorer(o, 1), Catch::Contains("safety_margin"));
}

TEST_CASE("heading: along the plan when moving, looking around when nothing in view is free", "[explore]") {
  const AnalyticMap room = open_side_room();
  LocalExplorer ex(greedy(), 1);
  VehicleState s = at_rest({0, 0, 1.5});
  const ReplanResult first = ex.replan(room, 0.0, s, {10, 0, 1.5}, 0);
  REQUIRE(first.outcome == ReplanOutcome::Planned);
  REQUIRE(first.heading);
  // From rest: toward the chosen candidate (+x, the direct step).
  CHECK(*first.heading == Approx(0.0).margin(1e-6));
  // On the way, moving along +x: the heading follows the planned velocity.
  double tau = 0;
  while (first.trajectory->evaluate(tau, 1).norm() < 0.5) tau += 0.01;
  s = on(*first.trajectory, tau);
  const ReplanResult moving = ex.replan(room, tau, s, {10, 0, 1.5}, 0);
  REQUIRE(moving.heading);
  CHECK(std::abs(*moving.heading) < 0.05);

  // Boxed in (no candidate, no guide): turn by scan_step per re-plan from the current yaw.
  const AnalyticMap cell(box(-0.55, -0.55, 0.95, 0.55, 0.55, 2.05), {});
  LocalExplorer boxed(greedy(), 1);
  VehicleState still = at_rest({0, 0, 1.5});
  still.yaw = 0.3;
  const ReplanResult r = boxed.replan(cell, 2.0, still, {5, 0, 1.5}, 0);
  CHECK(r.n_candidates == 0);
  REQUIRE(r.heading);
  CHECK(*r.heading == Approx(0.3 + boxed.options().scan_step));
  // With the guide: first toward its path (+x, the goal's side), then scanning on from there.
  ExplorerOptions guided = greedy();
  guided.use_guidance = true;
  LocalExplorer g(guided, 1);
  still.yaw = 2.5;
  const ReplanResult toward = g.replan(cell, 2.0, still, {5, 0, 1.5}, 0);
  REQUIRE(toward.heading);
  CHECK(std::abs(*toward.heading) < 0.2);
  still.yaw = *toward.heading;
  const ReplanResult scan = g.replan(cell, 2.25, still, {5, 0, 1.5}, 0);
  REQUIRE(scan.heading);
  CHECK(*scan.heading == Approx(still.yaw + guided.scan_step));
}

TEST_CASE("escape: a vehicle closer to a wall than the radius may still move away", "[explore]") {
  // Wall face at x = 1.0; the vehicle at x = 0.6 is 0.4 m from it, inside the 0.5 m radius.
  const AnalyticMap map(box(-4, -3, 0, 1.0, 3, 3), {box(1.0, -3.2, -0.2, 1.2, 3.2, 3.2)});
  LocalExplorer ex(greedy(), 1);
  const ReplanResult r = ex.replan(map, 0.0, at_rest({0.6, 0, 1.5}), {-3, 0, 1.5}, 0);
  CHECK(r.escape);
  REQUIRE(r.outcome == ReplanOutcome::Planned);
  // It moves away from the wall, never closer than where it started.
  const Trajectory& t = *r.trajectory;
  CHECK(t.evaluate(t.duration(), 0).x() < 0.0);
  for (double tau = 0; tau <= t.duration(); tau += 0.05) CHECK(map.distance(t.evaluate(tau, 0))->distance > 0.37);
  // Away from walls there is no escape.
  CHECK_FALSE(ex.replan(map, 0.25, at_rest({-2, 0, 1.5}), {-3, 0, 1.5}, 0).escape);
}
