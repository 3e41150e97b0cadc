// Intermediate goal selection on an analytic map: validity, progress, information gain, the
// goal shortcut and determinism.
#include <catch2/catch.hpp>

#include <cmath>

#include "analytic_map.hpp"
#include "augplan/explore/goal_selection.hpp"

using namespace augplan;
using namespace augplan::explore;
using namespace explore_test;

namespace {
constexpr double kPi = 3.14159265358979323846;
const Eigen::Vector3d kStart(0, 0, 1.5);
}  // namespace

TEST_CASE("information gain counts unobserved samples up to the first obstacle", "[explore]") {
  const AnalyticMap map = open_side_room();
  GoalSelectionOptions o;
  o.rays_h = 1;
  o.rays_v = 1;
  o.sensor_range = 3.0;
  o.ray_step = 0.25;
  // Looking +y from y = 2.1: samples at y = 2.35 .. 5.1, the 9 beyond y = 3 are unknown.
  CHECK(information_gain(map, {0, 2.1, 1.5}, kPi / 2, o) == Approx(9.0 / 12.0));
  // Looking at the wall x = 3 from x = 2: it blocks everything behind it.
  CHECK(information_gain(map, {2, 0, 1.5}, 0.0, o) == 0.0);
  // The full frustum toward the open side sees some unknown, toward the wall none.
  GoalSelectionOptions f;
  CHECK(information_gain(map, {0, 2.1, 1.5}, kPi / 2, f) > 0.4);
  CHECK(information_gain(map, {2, 0, 1.5}, 0.0, f) == 0.0);
  CHECK(observe(map, {0, 4, 1.5}) == Observation::Unobserved);
  CHECK(observe(map, {3.1, 0, 1.5}) == Observation::Obstacle);
  CHECK(observe(map, {0, 0, 1.5}) == Observation::Free);
}

TEST_CASE("candidates are known free, clear of obstacles and progress toward the goal", "[explore]") {
  const AnalyticMap map = open_side_room();
  GoalSelectionOptions o;
  o.w_gain = 0.0;
  Rng rng(1);
  const Eigen::Vector3d goal(10, 0, 1.5);
  const Selection sel = select_goals(map, kStart, goal, o, rng);
  CHECK(sel.n_sampled == 1 + 8 + 24);
  REQUIRE(sel.ranked.size() >= 10);
  for (const Candidate& c : sel.ranked) {
    CHECK(map.state(c.position) == VoxelState::Free);
    CHECK(map.distance(c.position)->distance > o.collision_radius);
    CHECK((c.position - kStart).head<2>().norm() <= o.horizon + 1e-9);
    CHECK(std::abs(c.position.z() - kStart.z()) <= o.max_climb + 1e-9);
  }
  for (std::size_t i = 1; i < sel.ranked.size(); ++i) CHECK(sel.ranked[i - 1].score >= sel.ranked[i].score);
  // Nothing in the way: the direct step of one horizon toward the goal wins with progress 2 m.
  const Candidate& best = sel.ranked.front();
  CHECK(best.kind == CandidateKind::Direct);
  CHECK(best.position.isApprox(Eigen::Vector3d(2, 0, 1.5)));
  CHECK(best.progress == Approx(2.0));
  CHECK(best.score == Approx(2.0));  // clearance 1 m = clearance_target: no penalty
}

TEST_CASE("candidates in collision or behind a wall are rejected", "[explore]") {
  // A wall across the room at x in [1, 1.2], y < 2: the direct step (2, 0) is behind it.
  AnalyticMap map(box(-3, -3, 0, 3, 3, 3), {box(1, -3, 0, 1.2, 2, 3)});
  GoalSelectionOptions o;
  o.w_gain = 0.0;
  Rng rng(3);
  const Selection sel = select_goals(map, kStart, {10, 0, 1.5}, o, rng);
  REQUIRE(!sel.ranked.empty());
  for (const Candidate& c : sel.ranked) {
    CHECK(c.kind != CandidateKind::Direct);
    CHECK(c.position.x() < 1.0 - o.collision_radius);  // nothing reachable in a straight line beyond the wall
    CHECK(segment_free(map, kStart, c.position, o.collision_radius));
  }
  CHECK_FALSE(segment_free(map, kStart, {2, 0, 1.5}, o.collision_radius));
}

TEST_CASE("a high gain weight prefers views of unknown space over progress", "[explore]") {
  const AnalyticMap map = open_side_room();
  const Eigen::Vector3d goal(10, 0, 1.5);  // behind the wall x = 3, nothing to see that way
  GoalSelectionOptions greedy;
  greedy.w_gain = 0.0;
  GoalSelectionOptions curious;
  curious.w_gain = 10.0;
  Rng a(5), b(5);
  const Candidate g = select_goals(map, kStart, goal, greedy, a).ranked.at(0);
  const Candidate c = select_goals(map, kStart, goal, curious, b).ranked.at(0);
  // Greedy heads for the wall (+x) and sees nothing new; curious turns toward the open side.
  CHECK(g.position.x() == Approx(2.0));
  CHECK(information_gain(map, g.position, g.yaw, curious) == 0.0);
  CHECK(c.position.y() > 1.0);
  CHECK(c.gain > 0.2);
  CHECK(c.progress < g.progress);
}

TEST_CASE("a known free goal within the horizon is tried first", "[explore]") {
  const AnalyticMap map = open_side_room();
  GoalSelectionOptions o;
  o.w_gain = 10.0;  // even when other candidates score higher
  Rng rng(2);
  const Eigen::Vector3d goal(1.2, -0.8, 1.4);
  const Selection sel = select_goals(map, kStart, goal, o, rng);
  REQUIRE(!sel.ranked.empty());
  CHECK(sel.ranked[0].kind == CandidateKind::Goal);
  CHECK(sel.ranked[0].position == goal);
  CHECK(sel.ranked[0].progress == Approx((goal - kStart).norm()));
  // A goal within the horizon but 0.2 m below the ceiling is not a candidate.
  Rng rng2(2);
  const Selection bad = select_goals(map, kStart, {0.5, 0.5, 2.8}, o, rng2);
  CHECK(bad.n_sampled == sel.n_sampled);
  for (const Candidate& c : bad.ranked) CHECK(c.kind != CandidateKind::Goal);
}

TEST_CASE("goal selection is deterministic by seed", "[explore]") {
  const AnalyticMap map = open_side_room();
  GoalSelectionOptions o;
  auto run = [&](std::uint64_t seed) {
    Rng rng(seed);
    return select_goals(map, kStart, {10, 2, 1.5}, o, rng);
  };
  const Selection a = run(11), b = run(11), c = run(12);
  REQUIRE(a.ranked.size() == b.ranked.size());
  for (std::size_t i = 0; i < a.ranked.size(); ++i) {
    CHECK(a.ranked[i].position == b.ranked[i].position);
    CHECK(a.ranked[i].score == b.ranked[i].score);
  }
  // Another seed moves the random candidates (the direct and direction ones stay).
  bool differs = a.ranked.size() != c.ranked.size();
  for (std::size_t i = 0; !differs && i < a.ranked.size(); ++i) differs = a.ranked[i].position != c.ranked[i].position;
  CHECK(differs);
}
