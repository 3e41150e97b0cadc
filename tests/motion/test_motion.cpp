// Motion models: waypoint path follower, perfect-tracking MAV, camera mount convention.
#include <catch2/catch.hpp>

#include <cmath>

#include "camera_mount.hpp"
#include "mav_model.hpp"
#include "waypoint_path.hpp"

using namespace augplan;
using namespace augplan::motion;

namespace {
constexpr double kPi = 3.14159265358979323846;
Waypoint wp(double x, double y, double z) { return {Eigen::Vector3d(x, y, z), std::nullopt}; }
Waypoint wpy(double x, double y, double z, double yaw) { return {Eigen::Vector3d(x, y, z), yaw}; }
}  // namespace

TEST_CASE("path follower: arrival times, speed and heading", "[motion][path]") {
  // Legs of 3 m, 4 m and 2 m (vertical) at 2 m/s: arrivals at 0, 1.5, 3.5, 4.5 s.
  const WaypointPath path({wp(0, 0, 1), wp(3, 0, 1), wp(3, 4, 1), wp(3, 4, 3)}, 2.0, false);
  CHECK(path.duration() == Approx(4.5));
  const double arrivals[] = {0.0, 1.5, 3.5, 4.5};
  const Eigen::Vector3d points[] = {{0, 0, 1}, {3, 0, 1}, {3, 4, 1}, {3, 4, 3}};
  for (int i = 0; i < 4; ++i) {
    CHECK(path.arrival_time(i) == Approx(arrivals[i]));
    CHECK((path.sample(arrivals[i]).position - points[i]).norm() < 1e-12);
  }
  // Speed respected everywhere: distance between samples 10 ms apart <= 2 m/s * 10 ms,
  // and the reported velocity has norm 2 until the end.
  Eigen::Vector3d prev = path.sample(0).position;
  for (int k = 1; k <= 450; ++k) {
    const PathSample s = path.sample(0.01 * k);
    REQUIRE((s.position - prev).norm() <= 0.02 + 1e-9);
    if (k < 450) REQUIRE(s.velocity.norm() == Approx(2.0));
    prev = s.position;
  }
  const PathSample mid = path.sample(2.5);  // 2 m along the second leg
  CHECK((mid.position - Eigen::Vector3d(3, 2, 1)).norm() < 1e-12);
  CHECK(mid.velocity.isApprox(Eigen::Vector3d(0, 2, 0)));
  // Yaw faces the travel direction; the vertical leg keeps the previous heading.
  CHECK(path.sample(0.7).yaw == Approx(0.0).margin(1e-12));
  CHECK(path.sample(2.0).yaw == Approx(kPi / 2));
  CHECK(path.sample(4.0).yaw == Approx(kPi / 2));
  // The end: finished, at rest on the last waypoint.
  const PathSample end = path.sample(7.0);
  CHECK(end.finished);
  CHECK_FALSE(path.sample(4.49).finished);
  CHECK(end.velocity.norm() == 0.0);
  CHECK((end.position - points[3]).norm() < 1e-12);
}

TEST_CASE("path follower: given yaw, loop and bad input", "[motion][path]") {
  const WaypointPath yawed({wpy(0, 0, 0, 0), wpy(1, 0, 0, kPi / 2), wpy(1, 1, 0, -kPi / 2)}, 1.0, false);
  CHECK(yawed.sample(0.5).yaw == Approx(kPi / 4));
  CHECK(yawed.sample(0.5).yaw_rate == Approx(kPi / 2));
  // From +90 to -90 deg the shortest way is ambiguous (180 deg); wrap picks (-pi, pi].
  CHECK(std::abs(yawed.sample(2.0).yaw) == Approx(kPi / 2));

  const WaypointPath loop({wp(0, 0, 0), wp(1, 0, 0), wp(1, 1, 0)}, 1.0, true);
  CHECK(loop.duration() == Approx(2.0 + std::sqrt(2.0)));
  CHECK(loop.sample(loop.duration() + 0.5).position.isApprox(loop.sample(0.5).position));
  CHECK((loop.sample(loop.duration()).position - Eigen::Vector3d::Zero()).norm() < 1e-9);
  CHECK_FALSE(loop.sample(100.0).finished);

  CHECK_THROWS_AS(WaypointPath({}, 1.0, false), std::invalid_argument);
  CHECK_THROWS_AS(WaypointPath({wp(0, 0, 0)}, 0.0, false), std::invalid_argument);
  CHECK_THROWS_AS(WaypointPath({wp(0, 0, 0), wpy(1, 0, 0, 1)}, 1.0, false), std::invalid_argument);
  const WaypointPath single({wp(1, 2, 3)}, 1.0, false);
  CHECK(single.sample(0).finished);
  CHECK(single.sample(0).position.isApprox(Eigen::Vector3d(1, 2, 3)));
}

TEST_CASE("camera mount: optical frame looks along body x", "[motion][camera]") {
  CameraMount m;
  Eigen::Isometry3d T = m.T_body_camera();
  CHECK(T.linear().col(2).isApprox(Eigen::Vector3d(1, 0, 0)));   // camera z = body x
  CHECK(T.linear().col(0).isApprox(Eigen::Vector3d(0, -1, 0)));  // camera x = -body y
  CHECK(T.linear().col(1).isApprox(Eigen::Vector3d(0, 0, -1)));  // camera y = -body z
  CHECK(T.linear().determinant() == Approx(1.0));
  m.pitch = 30.0 * kPi / 180;
  m.offset = Eigen::Vector3d(0.1, 0, -0.05);
  T = m.T_body_camera();
  CHECK(T.linear().col(2).isApprox(Eigen::Vector3d(std::cos(kPi / 6), 0, -std::sin(kPi / 6))));  // looks down
  CHECK(T.linear().col(0).isApprox(Eigen::Vector3d(0, -1, 0)));
  CHECK(T.translation().isApprox(Eigen::Vector3d(0.1, 0, -0.05)));
}

namespace {
// Two quadratic/cubic pieces: p(t) = c0 + c1 t + c2 t^2 + c3 t^3 (local time).
std::shared_ptr<Trajectory> make_trajectory(double t_start, const Eigen::Vector3d& start) {
  auto tr = std::make_shared<Trajectory>();
  tr->status = PlanStatus::Success;
  tr->t_start = t_start;
  PolynomialSegment a;
  a.duration = 2.0;
  a.coefficients = Eigen::MatrixXd::Zero(3, 4);
  a.coefficients.col(0) = start;
  a.coefficients.col(1) = Eigen::Vector3d(0.5, 0.2, 0.0);
  a.coefficients.col(2) = Eigen::Vector3d(0.25, 0.0, 0.1);
  a.coefficients.col(3) = Eigen::Vector3d(0.0, 0.05, -0.02);
  PolynomialSegment b;
  b.duration = 1.5;
  b.coefficients = Eigen::MatrixXd::Zero(3, 2);
  Trajectory only_a;
  only_a.segments = {a};
  b.coefficients.col(0) = only_a.evaluate(2.0);
  b.coefficients.col(1) = Eigen::Vector3d(1.0, 0.0, 0.0);
  tr->segments = {a, b};
  return tr;
}
}  // namespace

TEST_CASE("mav: hover, exact tracking, hold, replacement", "[motion][mav]") {
  MavParams p;
  p.start_position = Eigen::Vector3d(1, 2, 1.5);
  MavSimulator mav(p);
  // Hover before any trajectory.
  for (double t : {0.0, 0.1, 0.2}) {
    const VehicleState s = mav.step(t);
    CHECK(s.position == p.start_position);
    CHECK(s.velocity.norm() == 0.0);
  }
  auto tr = make_trajectory(1.0, p.start_position);
  mav.set_trajectory(tr);
  // Queued with t_start = 1: still hovering at 0.5.
  CHECK(mav.step(0.5).position == p.start_position);
  // Follows the polynomial exactly (position, velocity, acceleration).
  for (int k = 0; k < 35; ++k) {
    const double t = 1.0 + 0.1 * k;
    const VehicleState s = mav.step(t);
    INFO("t = " << t);
    REQUIRE((s.position - tr->evaluate(t - 1.0, 0)).norm() < 1e-12);
    REQUIRE((s.velocity - tr->evaluate(t - 1.0, 1)).norm() < 1e-12);
    REQUIRE((s.acceleration - tr->evaluate(t - 1.0, 2)).norm() < 1e-12);
  }
  // Holds the final position after the end (t_start + 3.5 s).
  const Eigen::Vector3d end = tr->evaluate(3.5);
  for (double t : {4.5, 5.0, 8.0}) {
    const VehicleState s = mav.step(t);
    CHECK((s.position - end).norm() < 1e-12);
    CHECK(s.velocity.norm() == 0.0);
  }
  // A new trajectory starting at 9 replaces... and a later one replaces it mid-flight at 10.
  auto second = make_trajectory(9.0, end);
  mav.set_trajectory(second);
  CHECK((mav.step(9.5).position - second->evaluate(0.5)).norm() < 1e-12);
  auto third = make_trajectory(10.0, second->evaluate(1.0) + Eigen::Vector3d(0, 0, 0.0));
  third->segments[0].coefficients.col(1) = Eigen::Vector3d(-1.0, 0, 0);
  mav.set_trajectory(third);
  CHECK((mav.step(9.9).position - second->evaluate(0.9)).norm() < 1e-12);  // old one until 10
  CHECK((mav.step(10.0).position - third->evaluate(0.0)).norm() < 1e-12);
  CHECK((mav.step(10.7).position - third->evaluate(0.7)).norm() < 1e-12);
  CHECK(mav.active() == third.get());
}

TEST_CASE("mav: reset places the vehicle at rest and drops queued trajectories", "[motion][mav]") {
  MavParams p;
  p.start_position = Eigen::Vector3d(0, 0, 1);
  MavSimulator mav(p);
  mav.set_trajectory(make_trajectory(0.5, p.start_position));
  mav.reset(Eigen::Vector3d(3, -1, 1.2), 1.0);
  for (double t : {0.0, 1.0, 2.0}) {
    const VehicleState s = mav.step(t);
    CHECK(s.position == Eigen::Vector3d(3, -1, 1.2));
    CHECK(s.velocity.norm() == 0.0);
    CHECK(s.yaw == Approx(1.0));
  }
  CHECK(mav.active() == nullptr);
}

namespace {

/// 1 m/s along +y from the origin for 5 s (one linear segment).
std::shared_ptr<Trajectory> along_y_trajectory() {
  auto tr = std::make_shared<Trajectory>();
  tr->status = PlanStatus::Success;
  PolynomialSegment s;
  s.duration = 5.0;
  s.coefficients = Eigen::MatrixXd::Zero(3, 2);
  s.coefficients.col(1) = Eigen::Vector3d(0, 1, 0);
  tr->segments = {s};
  return tr;
}

}  // namespace

TEST_CASE("mav: yaw follows the velocity, rate limited, kept when slow", "[motion][mav]") {
  MavParams p;
  p.start_position = Eigen::Vector3d::Zero();
  p.yaw_time_constant = 0.0;            // pure rate limit
  p.max_yaw_rate = 90.0 * kPi / 180.0;  // 9 deg per 0.1 s step
  MavSimulator mav(p);
  auto tr = along_y_trajectory();  // 1 m/s along +y for 5 s
  mav.step(0.0);
  mav.set_trajectory(tr);
  double prev = 0.0;
  for (int k = 0; k <= 20; ++k) {
    const VehicleState st = mav.step(0.1 * k);
    REQUIRE(std::abs(st.yaw - prev) <= 9.0 * kPi / 180 + 1e-9);
    prev = st.yaw;
    if (k <= 10) REQUIRE(st.yaw == Approx(std::min(k * 9.0, 90.0) * kPi / 180).margin(1e-9));
  }
  CHECK(prev == Approx(kPi / 2));
  // After the end (hover) the heading is kept.
  CHECK(mav.step(6.0).yaw == Approx(kPi / 2));

  // Slow motion (0.1 m/s < 0.2 m/s) does not turn the vehicle.
  MavSimulator slow(p);
  auto crawl = std::make_shared<Trajectory>(*tr);
  crawl->segments[0].coefficients.col(1) = Eigen::Vector3d(0, 0.1, 0);
  slow.set_trajectory(crawl);
  for (int k = 0; k <= 20; ++k) CHECK(slow.step(0.1 * k).yaw == 0.0);

  // With smoothing, the heading approaches the target monotonically without overshoot.
  p.yaw_time_constant = 0.3;
  MavSimulator smooth(p);
  smooth.set_trajectory(tr);
  double last = 0;
  for (int k = 0; k <= 40; ++k) {
    const double y = smooth.step(0.1 * k).yaw;
    REQUIRE(y >= last - 1e-12);
    REQUIRE(y <= kPi / 2 + 1e-12);
    last = y;
  }
  CHECK(last == Approx(kPi / 2).margin(0.01));
}

TEST_CASE("mav: commanded heading turns the vehicle at any speed, rate limited", "[motion][mav]") {
  MavParams p;
  p.start_position = Eigen::Vector3d::Zero();
  p.yaw_time_constant = 0.0;
  p.max_yaw_rate = 90.0 * kPi / 180.0;  // 9 deg per 0.1 s step
  p.yaw_commanded = true;
  MavSimulator mav(p);
  auto tr = along_y_trajectory();  // 1 m/s along +y for 5 s
  mav.step(0.0);
  mav.set_trajectory(tr);
  // Until the first command: the velocity heading (+y).
  for (int k = 1; k <= 10; ++k) mav.step(0.1 * k);
  CHECK(mav.step(1.0).yaw == Approx(kPi / 2));
  // Commanded -y while flying +y: it turns (9 deg per step, the short way round is either).
  mav.set_heading(-kPi / 2);
  double prev = kPi / 2;
  for (int k = 11; k <= 30; ++k) {
    const double yaw = mav.step(0.1 * k).yaw;
    const double step = std::abs(std::remainder(yaw - prev, 2 * kPi));
    REQUIRE(step <= 9.0 * kPi / 180 + 1e-9);
    prev = yaw;
  }
  CHECK(std::abs(std::remainder(prev + kPi / 2, 2 * kPi)) < 1e-9);
  // At rest (after the end) a command still turns it: a planner can look around in place.
  mav.step(6.0);
  mav.set_heading(0.0);
  double yaw = 0;
  for (int k = 1; k <= 12; ++k) yaw = mav.step(6.0 + 0.1 * k).yaw;
  CHECK(yaw == Approx(0.0).margin(1e-9));
  CHECK(mav.step(7.3).position.isApprox(Eigen::Vector3d(0, 5, 0), 1e-9));
}
