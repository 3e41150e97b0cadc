// plan.richter / plan.loco loaded from the built plugin, in small pipelines.
#include <catch2/catch.hpp>
#include <cmath>

#include "augplan/runtime/graph.hpp"
#include "augplan/runtime/pipeline_loader.hpp"
#include "augplan/runtime/plugin_registry.hpp"
#include "augplan/runtime/runner.hpp"
#include "augplan/trajectory/extrema.hpp"
#include "augplan/trajectory/local_planning.hpp"
#include "augplan/testing/analytic_map.hpp"
#include "augplan/trajectory/polynomial.hpp"
#include "augplan_test_support.hpp"
#include "collecting_sink.hpp"

using namespace augplan;
using Catch::Matchers::Contains;

namespace {

/// Emits the sphere map once, then the path of `waypoints` (goal_id 7) at tick 0 and, when
/// `fail_second`, a failed path (no_path, goal_id 8) at tick 1.
class PathSource final : public Stage {
 public:
  explicit PathSource(StageContext& ctx)
      : waypoints_(ctx.params().get<DoubleMatrix>("waypoints")),
        sphere_(ctx.params().get<std::vector<double>>("sphere")),
        fail_second_(ctx.params().boolean("fail_second")) {}
  void process(Io& io) override {
    if (k_ == 0) {
      auto m = io.make<MapHandle>();
      m->map = std::make_shared<const testing::AnalyticMap>(
          testing::AnalyticMap::sphere(Eigen::Vector3d(sphere_[0], sphere_[1], sphere_[2]), sphere_[3]));
      io.emit<MapHandle>("map", std::move(m));
      auto p = io.make<Path>();
      p->status = PlanStatus::Success;
      for (const auto& w : waypoints_) p->waypoints.emplace_back(w[0], w[1], w[2]);
      p->goal_id = 7;
      io.emit<Path>("path", std::move(p));
    } else if (k_ == 1 && fail_second_) {
      auto p = io.make<Path>();
      p->status = PlanStatus::NoPath;
      p->detail = "no solution within 5 s";
      p->goal_id = 8;
      io.emit<Path>("path", std::move(p));
    } else {
      io.end_of_stream();
    }
    ++k_;
  }

 private:
  DoubleMatrix waypoints_;
  std::vector<double> sphere_;
  bool fail_second_;
  int k_ = 0;
};

const PluginRegistry& registry() {
  static PluginRegistry* reg = [] {
    auto* r = new PluginRegistry();
    r->load_library(AUGPLAN_BINARY_DIR "/lib/augplan/plugins/libaugplan_trajectory.so");
    r->add_builtin("test", {StageSpec::of<PathSource>("test.paths", "emits a map and paths")
                                .output<MapHandle>("map", "")
                                .output<Path>("path", "")
                                .param(ParamSpec::matrix("waypoints"))
                                .param(ParamSpec::reals("sphere", {3, 0, 1, 0.5}).with_length(4))
                                .param(ParamSpec::boolean("fail_second", false)),
                            test::collecting_sink_spec()});
    return r;
  }();
  return *reg;
}

// A detour around the sphere at (3, 0, 1), then a straight path through a sphere just off the line.
const char* kPipeline = R"(
stages:
  src:
    type: test.paths
    params: {waypoints: [[0, 0, 1], [3, -1.5, 1], [6, 0, 1]], fail_second: true}
  richter:
    type: plan.richter
    params: {v_max: 1.5, a_max: 1.0, collision_radius: 0.3}
    inputs: {path: src.path, map: src.map}
  loco:
    type: plan.loco
    params: {v_max: 1.5, a_max: 1.0, collision_radius: 0.3}
    inputs: {path: src.path, map: src.map}
  sink_r: {type: test.sink, params: {key: richter}, inputs: {in: richter.trajectory}}
  sink_l: {type: test.sink, params: {key: loco}, inputs: {in: loco.trajectory}}
)";

Graph build(const std::vector<std::string>& overrides = {}) {
  const auto file = test::write_file(test::temp_dir("trajectory") / "p.yaml", kPipeline);
  return build_graph(load_pipeline(file, overrides), file, registry());
}

std::vector<std::shared_ptr<const Trajectory>> take(const std::string& key) {
  std::lock_guard<std::mutex> lock(test::collected().mutex);
  std::vector<std::shared_ptr<const Trajectory>> out;
  for (const auto& m : test::collected().packets[key]) out.push_back(message_cast<Trajectory>(m));
  test::collected().packets[key].clear();
  return out;
}

const Metrics* report_of(const RunResult& r, const std::string& stage, std::int64_t tick) {
  for (const auto& rec : r.records)
    if (rec.stage == stage && rec.tick == tick) return rec.metrics.get();
  return nullptr;
}

std::string label(const Metrics& m, const std::string& key) {
  for (const auto& [k, v] : m.labels)
    if (k == key) return v;
  return {};
}

}  // namespace

TEST_CASE("plan.richter and plan.loco stages: trajectories, failed paths, reports", "[trajectory][pipeline]") {
  const RunResult r = run_graph(build());
  INFO(r.error);
  REQUIRE(r.ok);
  const auto sphere = testing::AnalyticMap::sphere({3, 0, 1}, 0.5);
  for (const std::string key : {"richter", "loco"}) {
    INFO(key);
    const auto t = take(key);
    REQUIRE(t.size() == 2);
    REQUIRE(t[0]);
    CHECK(t[0]->status == PlanStatus::Success);
    CHECK(t[0]->goal_id == 7);
    CHECK(t[0]->t_start == 0.0);
    REQUIRE(t[0]->segments.size() >= 2);
    CHECK((t[0]->evaluate(0.0) - Eigen::Vector3d(0, 0, 1)).norm() < 1e-9);
    CHECK((t[0]->evaluate(t[0]->duration()) - Eigen::Vector3d(6, 0, 1)).norm() < 1e-9);
    CHECK(trajectory::check_trajectory(sphere, t[0]->segments, 0.3, true, 0.01).collision_free);
    CHECK(trajectory::max_magnitude(t[0]->segments, 1).value <= 1.5 + 1e-6);
    CHECK(trajectory::max_magnitude(t[0]->segments, 2).value <= 1.0 + 1e-6);
    // The failed path passes its status through, without segments.
    REQUIRE(t[1]);
    CHECK(t[1]->status == PlanStatus::NoPath);
    CHECK(t[1]->goal_id == 8);
    CHECK(t[1]->segments.empty());
    CHECK_THAT(t[1]->detail, Contains("no solution within 5 s"));

    const Metrics* ok = report_of(r, key, 0);
    REQUIRE(ok);
    CHECK(label(*ok, "status") == "success");
    CHECK(*ok->value("segments") == static_cast<double>(t[0]->segments.size()));
    CHECK(*ok->value("duration") == Approx(t[0]->duration()));
    CHECK(*ok->value("length") >= 2 * std::hypot(3.0, 1.5) * 0.9);
    CHECK(*ok->value("max_speed") <= 1.5 + 1e-6);
    CHECK(ok->value("solve_ms"));
    const Metrics* failed = report_of(r, key, 1);
    REQUIRE(failed);
    CHECK(label(*failed, "status") == "no_path");
    CHECK(*failed->value("segments") == 0);
  }
  const Metrics* loco = report_of(r, "loco", 0);
  CHECK(*loco->value("cost_after") <= *loco->value("cost_before"));
}

TEST_CASE("plan.loco pushes a straight path out of a sphere, plan.richter reports the collision",
          "[trajectory][pipeline]") {
  const RunResult r = run_graph(build({"src.params.waypoints=[[0, 0, 1], [2, 0, 1], [4, 0, 1], [6, 0, 1]]",
                                       "src.params.sphere=[3, 0.15, 1, 0.6]", "src.params.fail_second=false",
                                       "++richter.params.max_insertions=3"}));
  INFO(r.error);
  REQUIRE(r.ok);
  const auto rich = take("richter"), loco = take("loco");
  REQUIRE(rich.size() == 1);
  REQUIRE(loco.size() == 1);
  // Midpoint insertion cannot leave a straight line through an obstacle.
  CHECK(rich[0]->status == PlanStatus::InCollision);
  CHECK_THAT(rich[0]->detail, Contains("after 3 insertion(s)"));
  CHECK(*report_of(r, "richter", 0)->value("insertions") == 3);
  CHECK(rich[0]->segments.size() == 6);
  CHECK(loco[0]->status == PlanStatus::Success);
  const auto sphere = testing::AnalyticMap::sphere({3, 0.15, 1}, 0.6);
  CHECK(trajectory::check_trajectory(sphere, loco[0]->segments, 0.3, true, 0.01).collision_free);
  CHECK(*report_of(r, "loco", 0)->value("cost_after") < *report_of(r, "loco", 0)->value("cost_before"));
}

TEST_CASE("plan.richter / plan.loco: parameter errors", "[trajectory][pipeline]") {
  CHECK_THROWS_WITH(build({"richter.params.v_max=0"}), Contains("v_max"));
  CHECK_THROWS_WITH(build({"++richter.params.time_heuristic=fast"}), Contains("time_heuristic") && Contains("nfabian"));
  CHECK_THROWS_WITH(build({"++richter.params.derivative=9"}), Contains("derivative"));
  CHECK_THROWS_WITH(build({"++loco.params.w_smooth=0", "++loco.params.w_collision=0"}), Contains("nothing to optimise"));
  CHECK_THROWS_WITH(build({"++loco.params.max_insertions=3"}), Contains("max_insertions"));
  CHECK_THROWS_WITH(build({"~loco.inputs.map"}), Contains("map"));
}

TEST_CASE("plan.richter: time heuristics reach the segment times", "[trajectory][pipeline]") {
  // Without limit scaling the duration is the sum of the heuristic's times for the two legs.
  const double d = std::hypot(3.0, 1.5);
  const double ramp = 2 * (2 * 1.5 / 1.0 + (d - 1.5 * 1.5 / 1.0) / 1.5);
  const double nfabian = 2 * (2 * d / 1.5 * (1 + 6.5 * 1.5 / 1.0 * std::exp(-2 * d / 1.5)));
  for (const auto& [name, expected] : {std::pair<std::string, double>{"ramp", ramp}, {"nfabian", nfabian}}) {
    const RunResult r = run_graph(build({"++richter.params.time_heuristic=" + name, "++richter.params.respect_limits=false"}));
    REQUIRE(r.ok);
    take("richter");
    take("loco");
    const Metrics* m = report_of(r, "richter", 0);
    REQUIRE(m);
    INFO(name);
    CHECK(*m->value("insertions") == 0);
    CHECK(*m->value("duration") == Approx(expected).epsilon(1e-12));
  }
}
