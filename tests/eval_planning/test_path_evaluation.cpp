// evaluate_curve on hand-made curves with known answers: lengths, collisions against the box
// room's exact geometry and map, the goal tolerance boundary, the relative length.
#include <catch2/catch.hpp>

#include "path_evaluation.hpp"
#include "augplan/testing/analytic_map.hpp"
#include "augplan/testing/box_room.hpp"

using namespace augplan;
using namespace augplan::eval_planning;

namespace {

/// The divided box room and its exact map (0.1 m; `unknown` regions have no distance).
const augplan::testing::BoxRoom& room() {
  static const augplan::testing::BoxRoom r = augplan::testing::BoxRoom::divided_room();
  return r;
}
augplan::testing::AnalyticMap room_map(const std::vector<Eigen::AlignedBox3d>& unknown = {}) {
  return augplan::testing::AnalyticMap::of(room()).with_unknown(unknown).with_backend("box_room");
}

/// Constant-velocity trajectory a -> b in `duration` seconds (one linear segment).
Trajectory line(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double duration) {
  Trajectory t;
  PolynomialSegment s;
  s.duration = duration;
  s.coefficients = Eigen::MatrixXd::Zero(3, 2);
  s.coefficients.col(0) = a;
  s.coefficients.col(1) = (b - a) / duration;
  t.segments.push_back(s);
  return t;
}

}  // namespace

TEST_CASE("sample_trajectory: fixed steps plus the end point", "[eval_planning]") {
  const Trajectory t = line({0, 0, 1}, {4, 0, 1}, 2.0);
  const TimedPoints a = sample_trajectory(t, 0.05);
  REQUIRE(a.p.size() == 41);
  CHECK(a.t.back() == Approx(2.0));
  CHECK(a.p[20].x() == Approx(2.0));
  const TimedPoints b = sample_trajectory(t, 0.3);  // 0, 0.3, ..., 1.8, then 2.0
  REQUIRE(b.t.size() == 8);
  CHECK(b.t[6] == Approx(1.8));
  CHECK(b.t[7] == 2.0);
  CHECK(b.p[7].x() == Approx(4.0));
  CHECK(sample_trajectory(Trajectory{}, 0.1).p.empty());
  CHECK_THROWS(sample_trajectory(t, 0.0));
}

TEST_CASE("straight trajectory: length, time, straight-line ratio", "[eval_planning]") {
  const augplan::testing::BoxRoom& world = room();
  PlanningEvalParams o;
  o.collision_radius = 0.3;
  const TimedPoints c = sample_trajectory(line({0.5, 0.7, 1}, {2.5, 0.7, 1}, 2.0), 0.05);
  const PlanningEvalResult r = evaluate_curve(c, {0.5, 0.7, 1}, {2.5, 0.7, 1}, nullptr, &world, o);
  CHECK(r.path_length == Approx(2.0).epsilon(1e-12));
  CHECK(r.straight_line == Approx(2.0));
  CHECK(r.relative_length == Approx(1.0));
  CHECK(r.duration == Approx(2.0));
  CHECK(r.reached);
  CHECK(r.final_distance == Approx(0.0).margin(1e-12));
  REQUIRE(r.collision_world);
  CHECK_FALSE(*r.collision_world);
  CHECK(*r.min_clearance_world == Approx(0.4));  // the wall face at x = 2.9
  CHECK_FALSE(r.collision_map);                  // no map given: not judged
  CHECK(r.success());
}

TEST_CASE("a trajectory through the wall is a world collision, through the door it is not", "[eval_planning]") {
  const augplan::testing::BoxRoom& world = room();
  PlanningEvalParams o;
  o.collision_radius = 0.3;
  const PlanningEvalResult wall =
      evaluate_curve(sample_trajectory(line({2, 0.7, 1}, {4, 0.7, 1}, 2.0), 0.05), {2, 0.7, 1}, {4, 0.7, 1},
                     nullptr, &world, o);
  REQUIRE(wall.collision_world);
  CHECK(*wall.collision_world);
  CHECK(*wall.min_clearance_world == Approx(-0.1));  // the wall's mid-plane, 0.1 m deep
  CHECK(wall.reached);
  CHECK_FALSE(wall.success());

  const PlanningEvalResult door =
      evaluate_curve(sample_trajectory(line({2, 2, 1}, {4, 2, 1}, 2.0), 0.05), {2, 2, 1}, {4, 2, 1}, nullptr,
                     &world, o);
  CHECK_FALSE(*door.collision_world);
  CHECK(*door.min_clearance_world == Approx(0.5));  // 0.5 m from both jambs
  CHECK(door.success());

  // Collision at the radius itself: distance <= radius collides.
  o.collision_radius = 0.5;
  const PlanningEvalResult tight =
      evaluate_curve(sample_trajectory(line({2, 2, 1}, {4, 2, 1}, 2.0), 0.05), {2, 2, 1}, {4, 2, 1}, nullptr,
                     &world, o);
  CHECK(*tight.collision_world);
}

TEST_CASE("collisions against the map: unknown space counts, sparse vertices are densified", "[eval_planning]") {
  const augplan::testing::AnalyticMap map = room_map({augplan::testing::box(1.4, 0, 0, 1.6, 4, 3)});  // an unknown slab at x = 1.5
  const augplan::testing::BoxRoom& world = room();
  PlanningEvalParams o;
  o.collision_radius = 0.3;
  // Two vertices only: the checks every 0.05 m (half the map's 0.1 m voxels) find the slab.
  const TimedPoints c = from_path({{0.5, 2, 1}, {2.5, 2, 1}});
  const PlanningEvalResult r = evaluate_curve(c, {0.5, 2, 1}, {2.5, 2, 1}, &map, &world, o);
  REQUIRE(r.collision_map);
  CHECK(*r.collision_map);
  CHECK_FALSE(*r.collision_world);  // the slab is only unknown, not an obstacle
  CHECK(*r.min_clearance_map == Approx(0.5));  // the start, 0.5 m from the wall x = 0
  CHECK_FALSE(r.success());
  const PlanningEvalResult free = evaluate_curve(from_path({{0.5, 1, 1}, {1.3, 1, 1}}), {0.5, 1, 1}, {1.3, 1, 1},
                                                 &map, &world, o);
  CHECK_FALSE(*free.collision_map);
  CHECK(free.success());
}

TEST_CASE("goal tolerance boundary and relative length", "[eval_planning]") {
  PlanningEvalParams o;
  o.goal_tolerance = 1.0;
  // (0,0,1) -> (3,0,1) -> (3,4,1): 7 m against a 5 m straight line.
  const TimedPoints c = from_path({{0, 0, 1}, {3, 0, 1}, {3, 4, 1}});
  CHECK(c.t.back() == 7.0);
  const PlanningEvalResult r = evaluate_curve(c, {0, 0, 1}, {3, 5, 1}, nullptr, nullptr, o);
  CHECK(r.path_length == 7.0);
  CHECK(r.straight_line == Approx(std::sqrt(34.0)));
  CHECK(r.relative_length == Approx(7.0 / std::sqrt(34.0)));
  CHECK(r.final_distance == 1.0);
  CHECK(r.reached);  // exactly at the tolerance: reached
  const PlanningEvalResult beyond = evaluate_curve(c, {0, 0, 1}, {3, 5.000001, 1}, nullptr, nullptr, o);
  CHECK_FALSE(beyond.reached);
  CHECK_FALSE(beyond.success());
  // The relative length uses the start given, not the curve's first point.
  const PlanningEvalResult rel = evaluate_curve(c, {3, 0, 1}, {3, 4, 1}, nullptr, nullptr, o);
  CHECK(rel.relative_length == Approx(7.0 / 4.0));
  CHECK_THROWS(evaluate_curve(TimedPoints{}, {0, 0, 0}, {1, 0, 0}, nullptr, nullptr, o));
}

TEST_CASE("the closest approach names the surface's material and the map's distance there", "[eval_planning]") {
  augplan::testing::BoxRoom world(augplan::testing::box(0, 0, 0, 6, 4, 3));  // textured walls
  world.add_box({3.0, 1.0, 0.0}, {3.2, 1.5, 3.0}, Material::Textureless);   // a pillar 0.5 m off the path
  const augplan::testing::AnalyticMap map = augplan::testing::AnalyticMap::of(world).with_backend("box_room");
  PlanningEvalParams o;
  o.collision_radius = 0.3;
  const TimedPoints c = sample_trajectory(line({1, 2, 1}, {5, 2, 1}, 4.0), 0.05);
  const PlanningEvalResult r = evaluate_curve(c, {1, 2, 1}, {5, 2, 1}, &map, &world, o);
  REQUIRE(r.closest_world);
  CHECK(*r.min_clearance_world == Approx(0.5));
  CHECK(r.closest_world->point.x() >= 3.0 - 1e-9);
  CHECK(r.closest_world->point.x() <= 3.2 + 1e-9);
  CHECK(r.closest_world->t == Approx(r.closest_world->point.x() - 1.0));  // 1 m/s from x = 1
  CHECK(r.closest_world->material == Material::Textureless);
  REQUIRE(r.closest_world->map_distance);
  CHECK(*r.closest_world->map_distance == Approx(0.5).margin(0.1));
  // Without a map: the material still, no map distance; without a world: nothing.
  const PlanningEvalResult no_map = evaluate_curve(c, {1, 2, 1}, {5, 2, 1}, nullptr, &world, o);
  CHECK(no_map.closest_world->material == Material::Textureless);
  CHECK_FALSE(no_map.closest_world->map_distance);
  CHECK_FALSE(evaluate_curve(c, {1, 2, 1}, {5, 2, 1}, &map, nullptr, o).closest_world);
  // Nearer the textured wall at y = 4 than the pillar: that wall's material.
  const PlanningEvalResult wall =
      evaluate_curve(sample_trajectory(line({1, 3.7, 1}, {2, 3.7, 1}, 1.0), 0.05), {1, 3.7, 1}, {2, 3.7, 1}, &map,
                     &world, o);
  CHECK(wall.closest_world->material == Material::Textured);
  CHECK(*wall.min_clearance_world == Approx(0.3));
}
