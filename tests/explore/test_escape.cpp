// Escaping local minima: the optimistic cost-to-go on an analytic U-shaped trap, and the closed
// re-planning loop (perfect tracking) that greedy straight-line progress leaves stuck in the
// trap while the guided explorer flies out of the open end and around to the goal.
#include <catch2/catch.hpp>

#include "analytic_map.hpp"
#include "augplan/explore/cost_to_go.hpp"
#include "augplan/explore/local_explorer.hpp"

using namespace augplan;
using namespace augplan::explore;
using namespace explore_test;

namespace {

/// Known free x, y in [-4, 5], z in [0, 3] (floor and ceiling walls), and a U of full-height
/// walls 0.2 m thick: the closed end at x in [1, 1.2], the arms at |y| in [1.5, 1.7] from x = -1.5
/// to 1.2. The U opens toward -x; the vehicle starts inside at the origin, the goal is behind
/// the closed end at (3, 0).
AnalyticMap u_trap() {
  return AnalyticMap(box(-4, -4, 0, 5, 4, 3),
                     {box(1, -1.7, -0.2, 1.2, 1.7, 3.2), box(-1.5, 1.5, -0.2, 1.2, 1.7, 3.2),
                      box(-1.5, -1.7, -0.2, 1.2, -1.5, 3.2), box(-4.2, -4.2, -0.2, 5.2, 4.2, 0),
                      box(-4.2, -4.2, 3, 5.2, 4.2, 3.2)});
}

const Eigen::Vector3d kStart(0, 0, 1.5);
const Eigen::Vector3d kGoal(3, 0, 1.5);

struct Flight {
  double closest = 1e9;  // m, closest approach to the goal
  bool left_trap = false;
  int stuck_replans = 0;
  bool reached = false;
  double time = 0.0;
};

/// Re-plans every 0.25 s for at most `seconds`, the vehicle tracking each trajectory perfectly.
Flight fly(const AnalyticMap& map, ExplorerOptions o, double seconds) {
  LocalExplorer ex(o, 3);
  VehicleState s;
  s.position = kStart;
  Flight f;
  for (double t = 0; t <= seconds; t += 0.25) {
    const ReplanResult r = ex.replan(map, t, s, kGoal, 1);
    f.stuck_replans += r.stuck;
    if (r.outcome == ReplanOutcome::Reached) {
      f.reached = true;
      f.time = t;
      break;
    }
    const auto& cur = ex.current();
    REQUIRE(cur);
    const double tau = std::min(t + 0.25 - cur->t_start, cur->duration());
    s.position = cur->evaluate(tau, 0);
    s.velocity = tau < cur->duration() ? cur->evaluate(tau, 1) : Eigen::Vector3d::Zero();
    s.acceleration = tau < cur->duration() ? cur->evaluate(tau, 2) : Eigen::Vector3d::Zero();
    // Never inside a wall: perfect tracking of collision-checked trajectories.
    REQUIRE(map.distance(s.position));
    REQUIRE(map.distance(s.position)->distance > 0.3);
    f.closest = std::min(f.closest, (s.position - kGoal).norm());
    if (s.position.x() < -1.5 || std::abs(s.position.y()) > 1.7) f.left_trap = true;
  }
  return f;
}

ExplorerOptions base() {
  ExplorerOptions o;
  o.loco.collision_radius = 0.3;
  o.selection.w_gain = 0.0;  // the analytic map is fully known: no information to gain
  return o;
}

}  // namespace

TEST_CASE("cost-to-go routes out of the open end of a U-shaped trap", "[explore][escape]") {
  const AnalyticMap map = u_trap();
  CostToGoOptions o;
  o.resolution = 0.1;
  o.radius = 0.3;
  o.cover_map = false;  // the vehicle-goal box only
  o.clearance = 0.0;    // plain shortest paths: costs are lengths
  const CostToGo g = CostToGo::compute(map, kStart, kGoal, o);
  CHECK(g.nx() == 90);  // x in [-3, 6] with the 3 m margin
  CHECK(g.ny() == 60);  // y in [-3, 3]
  // Goal cell: 0; the wall and its 0.25 m inflation blocked.
  REQUIRE(g.at(kGoal));
  CHECK(*g.at(kGoal) == Approx(0.0));
  CHECK(g.blocked({1.1, 0, 1.5}));
  CHECK(g.blocked({1.35, 0, 1.5}));        // cell centre 0.2 m from the wall cells' centres
  CHECK_FALSE(g.blocked({1.45, 0, 1.5}));  // 0.3 m: beyond the 0.25 m inflation
  // The shortest way around: (0, 0) -> (-1.8, 1.8) -> (1.5, 1.8) -> (3, 0), about 8.1 m
  // (an 8-connected grid is up to 8 % longer); the straight line is 3 m.
  const auto h = g.at(kStart);
  REQUIRE(h);
  CHECK(*h > 7.6);
  CHECK(*h < 8.8);
  // Its first 2 m lead toward the opening (-x), not into the closed end.
  const auto q = g.along_path(kStart, 2.0);
  REQUIRE(q);
  CHECK(q->x() < -1.0);
  CHECK(std::abs(q->y()) > 0.5);
  CHECK(*g.at(*q) == Approx(*h - 2.0).margin(0.15));
  // Outside the grid: no cost-to-go.
  CHECK_FALSE(g.at({20, 0, 1.5}));
  CHECK_THROWS_WITH(CostToGo::compute(map, kStart, kGoal, CostToGoOptions{0.0, 3.0, 0.3}),
                    Catch::Contains("guidance_resolution"));
  CostToGoOptions bad = o;
  bad.clearance = -1.0;
  CHECK_THROWS_WITH(CostToGo::compute(map, kStart, kGoal, bad), Catch::Contains("guidance_clearance"));

  // Covering the map: the grid spans the map's bounds (walls to +-4.2 m, x up to 5.2 m) plus the
  // margin, so detours beyond the vehicle-goal box are on it.
  o.cover_map = true;
  const CostToGo wide = CostToGo::compute(map, kStart, kGoal, o);
  CHECK(wide.nx() == 154);  // x in [-7.2, 8.2]
  CHECK(wide.ny() == 144);  // y in [-7.2, 7.2]
  CHECK(*wide.at(kStart) <= *h + 1e-9);  // the detour may now leave y = +-3 (it is shorter)
  CHECK(*wide.at(kStart) > 7.6);
  // ... unless the map is larger than max_extent: the part around vehicle and goal is kept.
  o.max_extent = 10.0;
  const CostToGo capped = CostToGo::compute(map, kStart, kGoal, o);
  CHECK(capped.nx() == 100);
  CHECK(capped.ny() == 100);
}

TEST_CASE("the clearance preference keeps the guide off walls it could graze", "[explore][escape]") {
  // A wall along y = -1 (top face at -1.0) and open known space up to y = 3; start and goal
  // 0.5 m from the wall, 5 m apart.
  const AnalyticMap map(box(-2, -1, 0, 7, 3, 3), {box(-2, -1.2, -0.2, 7, -1.0, 3.2)});
  const Eigen::Vector3d a(0, -0.5, 1.5), b(5, -0.5, 1.5);
  CostToGoOptions o;
  o.resolution = 0.1;
  o.radius = 0.3;
  o.clearance = 0.0;
  const CostToGo plain = CostToGo::compute(map, a, b, o);
  const auto mid_plain = plain.along_path(a, 2.5);
  REQUIRE(mid_plain);
  CHECK(mid_plain->y() == Approx(-0.5).margin(0.1));  // the straight line along the wall
  CHECK(*plain.at(a) == Approx(5.0).margin(0.05));

  o.clearance = 1.0;
  o.clearance_weight = 2.0;
  const CostToGo kept = CostToGo::compute(map, a, b, o);
  const auto mid = kept.along_path(a, 2.5);  // metres along the path, not weighted cost
  REQUIRE(mid);
  CHECK(mid->y() > -0.15);  // moved out to about 1 m from the wall
  CHECK(*kept.at(a) > 5.0);  // weighted: above the length where the path runs near the wall
  CHECK(*kept.at(a) < 10.0); // below the cost of the straight line at factor 2
}

TEST_CASE("greedy straight-line progress stays in the U-shaped trap", "[explore][escape]") {
  ExplorerOptions o = base();
  o.use_guidance = false;
  o.stuck_time = 0.0;  // no stuck detector either
  const Flight f = fly(u_trap(), o, 40.0);
  CHECK_FALSE(f.reached);
  CHECK_FALSE(f.left_trap);
  CHECK(f.closest > 1.9);  // in front of the closed end (x <= 1 - 0.3), 2 m from the goal
  CHECK(f.stuck_replans == 0);
}

TEST_CASE("the stuck detector switches on in the trap when only the visited penalty helps", "[explore][escape]") {
  ExplorerOptions o = base();
  o.use_guidance = false;
  o.stuck_time = 4.0;
  const Flight f = fly(u_trap(), o, 20.0);
  CHECK(f.stuck_replans > 0);
}

TEST_CASE("the guided explorer flies out of the U-shaped trap and reaches the goal", "[explore][escape]") {
  const Flight f = fly(u_trap(), base(), 40.0);
  CHECK(f.left_trap);
  CHECK(f.reached);
  // About 8 m at <= 1 m/s with acceleration: well under 40 s.
  CHECK(f.time > 8.0);
  CHECK(f.time < 25.0);
  CHECK(f.stuck_replans == 0);
}

namespace {
/// The same map, declaring bounds 10 m larger on every side than the walls need.
class LooseBounds final : public MapQuery {
 public:
  explicit LooseBounds(const MapQuery& m) : m_(m) {}
  std::string backend() const override { return m_.backend(); }
  double resolution() const override { return m_.resolution(); }
  Eigen::AlignedBox3d bounds() const override {
    Eigen::AlignedBox3d b = m_.bounds();
    return Eigen::AlignedBox3d(b.min() - Eigen::Vector3d::Constant(10), b.max() + Eigen::Vector3d::Constant(10));
  }
  VoxelState state(const Eigen::Vector3d& p) const override { return m_.state(p); }
  std::optional<DistanceSample> distance(const Eigen::Vector3d& p) const override { return m_.distance(p); }

 private:
  const MapQuery& m_;
};
}  // namespace

TEST_CASE("cost-to-go scans only the map's bounds and finds the same guide as a scan of the whole grid",
          "[explore][escape]") {
  // The U-shaped trap with a wall one voxel thick on the bounds' +x face (x = 5.1-5.2).
  const AnalyticMap map(box(-4, -4, 0, 5, 4, 3),
                        {box(1, -1.7, -0.2, 1.2, 1.7, 3.2), box(-1.5, 1.5, -0.2, 1.2, 1.7, 3.2),
                         box(-1.5, -1.7, -0.2, 1.2, -1.5, 3.2), box(5.1, -4.2, -0.2, 5.2, 4.2, 3.2)});
  REQUIRE(map.bounds().max().x() == 5.2);
  const LooseBounds loose(map);
  CostToGoOptions o;
  o.cover_map = false;
  o.margin = 6.0;  // the grid reaches 0.8 m and more past the walls on every side
  const CostToGo tight_scan = CostToGo::compute(map, kStart, kGoal, o);
  const CostToGo full_scan = CostToGo::compute(loose, kStart, kGoal, o);
  REQUIRE(tight_scan.nx() == full_scan.nx());
  REQUIRE(tight_scan.ny() == full_scan.ny());
  CHECK(tight_scan.n_blocked() == full_scan.n_blocked());
  CHECK(tight_scan.n_blocked() > 100);
  int compared = 0;
  for (double x = -5.9; x < 8.9; x += 0.2)
    for (double y = -5.9; y < 5.9; y += 0.2) {
      const Eigen::Vector3d p(x, y, 1.5);
      REQUIRE(tight_scan.blocked(p) == full_scan.blocked(p));
      const auto a = tight_scan.at(p), b = full_scan.at(p);
      REQUIRE(a.has_value() == b.has_value());
      if (!a) continue;
      REQUIRE(*a == *b);
      ++compared;
    }
  CHECK(compared > 3000);
  // The wall on the bounds' face is on the guide, the margin beyond it is free.
  CHECK(tight_scan.blocked({5.1, 0, 1.5}));
  CHECK_FALSE(tight_scan.blocked({6.5, 0, 1.5}));
}
