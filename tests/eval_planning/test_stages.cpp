// plan.mission and eval.planning in pipelines: mission -> plan.rrt_star -> eval.planning on the
// box room (global, path only), a simulated straight flight (online: success, timeout, stop),
// the goal sequence, the CSV file, and configuration errors.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "augplan/messages.hpp"
#include "augplan/testing/analytic_map.hpp"
#include "augplan/testing/box_room.hpp"
#include "augplan_test_support.hpp"
#include "collecting_sink.hpp"

using namespace augplan;
using Catch::Matchers::Contains;

namespace {

/// The divided box room and its exact map (0.1 m; `unknown` regions have no distance).
const augplan::testing::BoxRoom& room() {
  static const augplan::testing::BoxRoom r = augplan::testing::BoxRoom::divided_room();
  return r;
}
augplan::testing::AnalyticMap room_map(const std::vector<Eigen::AlignedBox3d>& unknown = {}) {
  return augplan::testing::AnalyticMap::of(room()).with_unknown(unknown).with_backend("box_room");
}

/// Emits the box room's map and world once.
class RoomSource final : public Stage {
 public:
  explicit RoomSource(StageContext&) {}
  void process(Io& io) override {
    if (io.tick() > 0) return io.end_of_stream();
    auto m = io.make<MapHandle>();
    m->map = std::make_shared<augplan::testing::AnalyticMap>(room_map());
    io.emit<MapHandle>("map", std::move(m));
    auto w = io.make<WorldHandle>();
    w->world = std::make_shared<augplan::testing::BoxRoom>(room());
    io.emit<WorldHandle>("world", std::move(w));
  }
};

/// Flies along +x at 1 m/s from x = 1 at height 1.2 m and the given y; or, with a goal
/// connected, jumps to the newest goal.
class Vehicle final : public Stage {
 public:
  explicit Vehicle(StageContext& ctx) : y_(ctx.params().real("y")) {}
  void process(Io& io) override {
    auto s = io.make<VehicleState>();
    if (auto g = io.input<Goal>("goal")) s->position = g->position;
    else s->position = {1.0 + io.time(), y_, 1.2};
    io.emit<VehicleState>("state", std::move(s));
  }

 private:
  double y_;
};

/// Constant-velocity trajectory a -> b in `duration` seconds.
std::shared_ptr<Trajectory> line(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double duration) {
  auto t = std::make_shared<Trajectory>();
  t->status = PlanStatus::Success;
  PolynomialSegment s;
  s.duration = duration;
  s.coefficients = Eigen::MatrixXd::Zero(3, 2);
  s.coefficients.col(0) = a;
  s.coefficients.col(1) = (b - a) / duration;
  t->segments.push_back(s);
  return t;
}

/// A stand-in for RRT* + smoother. Tick 0: goal 0, a 2-vertex path and a 2 s trajectory through
/// the door; tick 1: goal 1, path, and a failed (InCollision) empty trajectory; tick 2: goal 2
/// and a path whose trajectory never comes.
class PlannerStandIn final : public Stage {
 public:
  explicit PlannerStandIn(StageContext&) {}
  void process(Io& io) override {
    const auto k = io.tick();
    if (k > 2) return io.end_of_stream();
    auto g = io.make<Goal>();
    g->id = static_cast<int>(k);
    g->position = {4, 2, 1};
    io.emit<Goal>("goal", std::move(g));
    auto p = io.make<Path>();
    p->status = PlanStatus::Success;
    p->goal_id = static_cast<int>(k);
    p->waypoints = {{1, 1, 1}, {2, 2, 1}, {4, 2, 1}};
    io.emit<Path>("path", std::move(p));
    if (k == 2) return;
    auto t = k == 0 ? line({2, 2, 1}, {4, 2, 1}, 2.0) : std::make_shared<Trajectory>();
    t->goal_id = static_cast<int>(k);
    t->stamp = io.time();
    if (k == 1) {
      t->status = PlanStatus::InCollision;
      t->detail = "hits the wall";
    }
    io.emit<Trajectory>("trajectory", std::move(t));
  }
};

const PluginRegistry& registry() {
  static PluginRegistry* reg = [] {
    auto* r = new PluginRegistry();
    r->load_library(AUGPLAN_BINARY_DIR "/lib/augplan/plugins/libaugplan_eval_planning.so");
    r->load_library(AUGPLAN_BINARY_DIR "/lib/augplan/plugins/libaugplan_rrt.so");
    r->add_builtin("eval_planning_test",
                   {StageSpec::of<RoomSource>("test.room", "box room map and world")
                        .output<MapHandle>("map", "")
                        .output<WorldHandle>("world", ""),
                    StageSpec::of<Vehicle>("test.vehicle", "straight flight or goal jumps")
                        .latched_input<Goal>("goal", "", false)
                        .output<VehicleState>("state", "")
                        .param(ParamSpec::real("y", 2.0)),
                    StageSpec::of<PlannerStandIn>("test.planner", "goals, paths and trajectories")
                        .output<Goal>("goal", "")
                        .output<Path>("path", "")
                        .output<Trajectory>("trajectory", ""),
                    augplan::test::collecting_sink_spec()});
    return r;
  }();
  return *reg;
}

std::filesystem::path g_dir;  // the folder of the last built pipeline

Graph build(const char* yaml, const std::vector<std::string>& overrides = {}) {
  const auto dir = g_dir = augplan::test::temp_dir("eval_planning");
  const auto file = augplan::test::write_file(dir / "p.yaml", yaml);
  BuildOptions opts;
  opts.output_dir = dir / "out";
  return build_graph(load_pipeline(file, overrides), file, registry(), opts);
}

std::string label(const Metrics& m, const std::string& key) {
  for (const auto& [k, v] : m.labels)
    if (k == key) return v;
  return "";
}

const char* kGlobal = R"(
seed: 5
stages:
  room: {type: test.room}
  mission: {type: plan.mission, params: {start: [1, 1, 1.2], goals: [[5, 1, 1.2], [3.0, 0.5, 1.0]]}}
  rrt:
    type: plan.rrt_star
    params: {collision_radius: 0.3, max_iterations: 800, time_limit: 30}
    inputs: {goal: mission.goal, start: mission.start, map: room.map}
  eval:
    type: eval.planning
    params: {collision_radius: 0.3, trajectory_file: paths.csv}
    inputs: {goal: mission.goal, start: mission.start, path: rrt.path, report: rrt.report,
             map: room.map, world: room.world}
)";

const char* kOnline = R"(
clock: {dt: 0.5, duration: 20}
stages:
  room: {type: test.room}
  mission: {type: plan.mission, params: {start: [1, 2, 1.2], goal: [5, 2, 1.2]}}
  vehicle: {type: test.vehicle}
  eval:
    type: eval.planning
    params: {collision_radius: 0.3}
    inputs: {goal: mission.goal, start: mission.start, state: vehicle.state, world: room.world}
)";

}  // namespace

TEST_CASE("mission -> rrt_star -> eval.planning: one judged trial per goal", "[eval_planning][pipeline]") {
  const Graph g = build(kGlobal);
  const RunResult r = run_graph(g);
  INFO(r.error);
  REQUIRE(r.ok);
  CHECK(r.stop_reason == "all sources ended");
  std::vector<const Metrics*> trials;
  for (const auto& rec : r.records)
    if (rec.stage == "eval") trials.push_back(rec.metrics.get());
  REQUIRE(trials.size() == 2);
  const Metrics& a = *trials[0];
  CHECK(*a.value("goal_id") == 0);
  CHECK(*a.value("success") == 1.0);
  CHECK(*a.value("collision_world") == 0.0);
  CHECK(*a.value("collision_map") == 0.0);
  CHECK(*a.value("min_clearance_world") > 0.3);
  CHECK(*a.value("straight_line") == Approx(4.0));
  CHECK(*a.value("path_length") >= 4.33 - 1e-3);  // around the door jamb (see tests/rrt)
  CHECK(*a.value("relative_length") == Approx(*a.value("path_length") / 4.0));
  CHECK(*a.value("rrt_path_length") == Approx(*a.value("path_length")));
  CHECK(a.value("planning_ms").has_value());
  CHECK_FALSE(a.value("time_s").has_value());  // a bare path has no time
  CHECK(label(a, "failure") == "none");
  CHECK(label(a, "mode") == "path");
  const Metrics& b = *trials[1];  // a goal inside the wall
  CHECK(*b.value("success") == 0.0);
  CHECK(label(b, "failure") == "goal_invalid");
  CHECK(label(b, "rrt_status") == "goal_invalid");

  const std::string csv = augplan::test::read_file(g_dir / "out" / "paths.csv");
  REQUIRE(csv.rfind("goal_id,t,x,y,z\n0,0.000000,1.000000,1.000000,1.200000\n", 0) == 0);
  CHECK(csv.find("\n1,") == std::string::npos);  // nothing for the failed goal
  // Same config, same metrics file.
  CHECK(metrics_json(g, r) == metrics_json(g, run_graph(g)));
}

TEST_CASE("eval.planning online: success stops the run, collisions and max_time fail it", "[eval_planning][pipeline]") {
  const RunResult ok = run_graph(build(kOnline));
  INFO(ok.error);
  REQUIRE(ok.ok);
  CHECK(ok.stop_reason.find("goal reached") != std::string::npos);
  CHECK(ok.ticks == 7);  // stopped after tick 6 (t = 3 s), not at the clock's 20 s
  REQUIRE(ok.records.size() == 1);
  const Metrics& m = *ok.records[0].metrics;
  // x = 1 + t through the door (y = 2) reaches x = 4, 1 m before the goal, at t = 3 s.
  CHECK(ok.records[0].tick == 6);
  CHECK(*m.value("success") == 1.0);
  CHECK(*m.value("time_s") == Approx(3.0));
  CHECK(*m.value("path_length") == Approx(3.0));
  CHECK(*m.value("final_distance") == Approx(1.0));
  CHECK(*m.value("relative_length") == Approx(0.75));
  CHECK(*m.value("collision_world") == 0.0);
  CHECK(*m.value("min_clearance_world") == Approx(0.5));  // the door jambs
  // The closest approach: in the door (x in [2.9, 3.1]), a textured jamb; the nearest flown
  // state is the tick at x = 3 (t = 2 s). No map connected: no map distances.
  CHECK(*m.value("closest_x") >= 2.9 - 1e-9);
  CHECK(*m.value("closest_x") <= 3.1 + 1e-9);
  CHECK(label(m, "closest_material") == "textured");
  CHECK(*m.value("passing_clearance") == Approx(0.5));
  CHECK_FALSE(m.value("passing_map_distance").has_value());
  CHECK_FALSE(m.value("closest_map_distance").has_value());
  CHECK(label(m, "mode") == "online");
  CHECK(label(m, "failure") == "none");

  // At y = 1 the flight crosses the wall: reached, but a ground-truth collision.
  const RunResult wall = run_graph(build(kOnline, {"vehicle.params.y=1.0", "mission.params.goal=[5, 1, 1.2]"}));
  REQUIRE(wall.records.size() == 1);
  CHECK(*wall.records[0].metrics->value("success") == 0.0);
  CHECK(*wall.records[0].metrics->value("reached") == 1.0);
  CHECK(*wall.records[0].metrics->value("collision_world") == 1.0);
  CHECK(label(*wall.records[0].metrics, "failure") == "collision_world");
  CHECK(*wall.records[0].metrics->value("passing_clearance") < 0.0);  // a tick inside the wall

  // max_time 1 s: failure "timeout" at t = 1 s and the run stops.
  const RunResult slow = run_graph(build(kOnline, {"++eval.params.max_time=1.0"}));
  REQUIRE(slow.ok);
  CHECK(slow.stop_reason.find("timed out") != std::string::npos);
  REQUIRE(slow.records.size() == 1);
  CHECK(*slow.records[0].metrics->value("success") == 0.0);
  CHECK(*slow.records[0].metrics->value("time_s") == Approx(1.0));
  CHECK(label(*slow.records[0].metrics, "failure") == "timeout");

  // Without stop_on_success the run goes on to the clock's end; the trial is reported once.
  const RunResult on = run_graph(build(kOnline, {"++eval.params.stop_on_success=false"}));
  CHECK(on.ticks == 40);  // 20 s at 0.5 s
  CHECK(on.records.size() == 1);
}

TEST_CASE("eval.planning map_collision_fails: the map's collisions fail a trial or are only reported",
          "[eval_planning][pipeline]") {
  // The door flight judged against the map alone with a radius wider than the 0.5 m jamb clearance.
  const std::vector<std::string> map_only = {"++eval.inputs.map=room.map", "~eval.inputs.world",
                                             "eval.params.collision_radius=0.6"};
  const RunResult fails = run_graph(build(kOnline, map_only));
  INFO(fails.error);
  REQUIRE(fails.records.size() == 1);
  const Metrics& f = *fails.records[0].metrics;
  CHECK(*f.value("success") == 0.0);
  CHECK(*f.value("collision_map") == 1.0);
  CHECK(*f.value("min_clearance_map") == Approx(0.5).margin(0.06));
  CHECK(label(f, "failure") == "collision_map");

  auto reported_only = map_only;
  reported_only.push_back("++eval.params.map_collision_fails=false");
  const RunResult reported = run_graph(build(kOnline, reported_only));
  REQUIRE(reported.records.size() == 1);
  const Metrics& r = *reported.records[0].metrics;
  CHECK(*r.value("success") == 1.0);
  CHECK(*r.value("collision_map") == 1.0);  // still measured
  CHECK(label(r, "failure") == "none");
}

TEST_CASE("eval.planning trajectory mode: sampled, status from the trajectory, missing ones fail",
          "[eval_planning][pipeline]") {
  const char* yaml = R"(
stages:
  room: {type: test.room}
  planner: {type: test.planner}
  eval:
    type: eval.planning
    params: {collision_radius: 0.3, sample_dt: 0.1, trajectory_file: traj.csv}
    inputs: {goal: planner.goal, path: planner.path, trajectory: planner.trajectory, world: room.world, map: room.map}
)";
  const RunResult r = run_graph(build(yaml));
  INFO(r.error);
  REQUIRE(r.ok);
  REQUIRE(r.records.size() == 3);
  const Metrics& a = *r.records[0].metrics;
  CHECK(r.records[0].tick == 0);
  CHECK(*a.value("success") == 1.0);
  CHECK(*a.value("time_s") == Approx(2.0));
  CHECK(*a.value("path_length") == Approx(2.0));
  CHECK(*a.value("straight_line") == Approx(2.0));  // no start input: from the first sample
  CHECK(*a.value("min_clearance_world") == Approx(0.5));
  CHECK(*a.value("rrt_path_length") == Approx(std::sqrt(2.0) + 2.0));
  CHECK(label(a, "mode") == "trajectory");
  const Metrics& b = *r.records[1].metrics;
  CHECK(*b.value("success") == 0.0);
  CHECK(label(b, "failure") == "in_collision");
  CHECK(label(b, "detail") == "hits the wall");
  const Metrics& c = *r.records[2].metrics;  // reported at the end of the run
  CHECK(r.records[2].summary);
  CHECK(*c.value("goal_id") == 2);
  CHECK(*c.value("success") == 0.0);
  CHECK(label(c, "detail") == "no trajectory for this path");
  const std::string csv = augplan::test::read_file(g_dir / "out" / "traj.csv");
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 1 + 21);  // header + 0, 0.1, ..., 2.0 s
  CHECK(csv.find("0,2.000000,4.000000,2.000000,1.000000\n") != std::string::npos);
  // A radius above the 0.5 m clearance: the same trajectory fails, labelled with the reason.
  const RunResult tight = run_graph(build(yaml, {"eval.params.collision_radius=0.6"}));
  REQUIRE(tight.ok);
  const Metrics& t = *tight.records[0].metrics;
  CHECK(*t.value("success") == 0.0);
  CHECK(*t.value("collision_world") == 1.0);
  CHECK(label(t, "failure") == "collision_world");
}

TEST_CASE("plan.mission sequence: the next goal when the current one is reached", "[eval_planning][pipeline]") {
  const char* yaml = R"(
clock: {dt: 1.0, duration: 10}
stages:
  mission:
    type: plan.mission
    params: {start: [0, 0, 1], goals: [[1, 0, 1], [2, 0, 1], [3, 0, 1]], mode: sequence, tolerance: 0.5}
    inputs: {state: vehicle.state~}
  vehicle: {type: test.vehicle, inputs: {goal: mission.goal}}
  goals: {type: test.sink, params: {key: mission_goals}, inputs: {in: mission.goal}}
  starts: {type: test.sink, params: {key: mission_starts}, inputs: {in: mission.start}}
)";
  auto& c = augplan::test::collected();
  c.packets.clear();
  const RunResult r = run_graph(build(yaml));
  INFO(r.error);
  REQUIRE(r.ok);
  const auto& goals = c.packets["mission_goals"];
  REQUIRE(goals.size() == 3);
  // Goal k is emitted at tick k: the vehicle jumps to it in the same tick (a forward edge), the
  // mission sees that over the back edge in the next one.
  for (int k = 0; k < 3; ++k) {
    const auto g = message_cast<Goal>(goals[k]);
    CHECK(g->id == k);
    CHECK(g->position.x() == k + 1);
    CHECK(g->tolerance == 0.5);
    CHECK(g->stamp == 1.0 * k);
  }
  REQUIRE(c.packets["mission_starts"].size() == 1);
  CHECK(message_cast<VehicleState>(c.packets["mission_starts"][0])->position == Eigen::Vector3d(0, 0, 1));
  c.packets.clear();
}

TEST_CASE("plan.mission and eval.planning: configuration errors", "[eval_planning][pipeline]") {
  CHECK_THROWS_WITH(build(kGlobal, {"~mission.params.goals"}), Contains("needs 'goal' or a non-empty 'goals'"));
  CHECK_THROWS_WITH(build(kGlobal, {"mission.params.goals=[[1, 2]]"}), Contains("goals"));
  CHECK_THROWS_WITH(build(kGlobal, {"++mission.params.mode=sequence"}), Contains("needs input 'state'"));
  CHECK_THROWS_WITH(build(kGlobal, {"++mission.params.mode=twice"}), Contains("mode"));
  CHECK_THROWS_WITH(build(kGlobal, {"~eval.inputs.goal"}), Contains("needs the goal"));
  CHECK_THROWS_WITH(build(kGlobal, {"~eval.inputs.path"}), Contains("'trajectory', 'path' or 'state'"));
  CHECK_THROWS_WITH(build(kGlobal, {"++eval.params.max_time=3"}), Contains("online mode"));
  CHECK_THROWS_WITH(build(kGlobal, {"eval.params.collision_radius=-1"}), Contains("collision_radius"));
}

TEST_CASE("plan.mission pair: ordered pair k of the waypoints, the paper's 7 * 6 trials", "[eval_planning][pipeline]") {
  const char* yaml = R"(
clock: {dt: 1.0, duration: 3}
stages:
  mission:
    type: plan.mission
    params: {waypoints: [[0, 0, 1], [1, 0, 1], [2, 0, 1], [3, 0, 1]], pair: 0}
  goals: {type: test.sink, params: {key: pair_goals}, inputs: {in: mission.goal}}
  starts: {type: test.sink, params: {key: pair_starts}, inputs: {in: mission.start}}
)";
  auto& c = augplan::test::collected();
  // 4 waypoints: pairs 0..11 = (0,1) (0,2) (0,3) (1,0) (1,2) (1,3) (2,0) ... (3,2).
  const std::vector<std::pair<int, int>> expected = {{0, 1}, {0, 3}, {1, 0}, {1, 2}, {2, 0}, {3, 2}};
  const std::vector<int> ks = {0, 2, 3, 4, 6, 11};
  for (std::size_t n = 0; n < ks.size(); ++n) {
    c.packets.clear();
    const RunResult r = run_graph(build(yaml, {"mission.params.pair=" + std::to_string(ks[n])}));
    REQUIRE(r.ok);
    REQUIRE(c.packets["pair_goals"].size() == 1);
    INFO("pair " << ks[n]);
    CHECK(message_cast<VehicleState>(c.packets["pair_starts"][0])->position.x() == expected[n].first);
    CHECK(message_cast<Goal>(c.packets["pair_goals"][0])->position.x() == expected[n].second);
  }
  c.packets.clear();
  CHECK_THROWS_WITH(build(yaml, {"mission.params.pair=12"}), Contains("pair 12 out of range: 4 waypoints give pairs 0..11"));
  CHECK_THROWS_WITH(build(yaml, {"~mission.params.waypoints"}), Contains("'pair' selects from 'waypoints'"));
  CHECK_THROWS_WITH(build(yaml, {"+mission.params.start=[0, 0, 1]"}), Contains("either 'pair'"));
  CHECK_THROWS_WITH(build(kGlobal, {"~mission.params.start"}), Contains("needs 'start'"));
}
