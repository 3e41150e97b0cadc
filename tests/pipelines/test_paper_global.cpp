// pipelines/paper/hall_map.yaml -> pipelines/paper/global_planning.yaml end to end, tiny: a 8 m
// lidar mapping flight along the hall's first leg, then RRT* (500 iterations) + Richter / loco
// between its ends, 2 trials each, judged against the lidar map and the world.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "pipeline_test_support.hpp"

using namespace augplan;
namespace fs = std::filesystem;

namespace {
Graph build(const fs::path& file, const std::vector<std::string>& overrides, const fs::path& out) {
  return test::build_pipeline(file, overrides, out);
}
// The values of the one record of `stage` in a metrics file.
nlohmann::json values_of(const nlohmann::json& metrics, const std::string& stage) {
  nlohmann::json found;
  int n = 0;
  for (const auto& rec : metrics["records"])
    if (rec["stage"] == stage && !rec.value("summary", false)) {
      found = rec["values"];
      ++n;
    }
  REQUIRE(n == 1);
  return found;
}
const std::string kStart = "[2.0, 2.0, 1.5]";   // the flight's first waypoint (pair A's start)
const std::string kGoal = "[10.0, 2.5, 1.5]";   // its second; 8.016 m away, > 1 m from everything
}  // namespace

TEST_CASE("paper global planning: hall map from a short lidar flight, RRT* + Richter / loco judged on it",
          "[pipelines]") {
  const fs::path maps = test::temp_dir("paper_global_maps");
  const fs::path src = AUGPLAN_SOURCE_DIR "/pipelines/paper";
  const Graph mapping = build(src / "hall_map.yaml",
                              {"vars.sensor=lidar", "vars.hall_flight=[" + kStart + ", " + kGoal + "]"}, maps);
  const RunResult m = run_graph(mapping);
  INFO(m.error);
  REQUIRE(m.ok);
  CHECK(m.ticks == 42);  // 8.016 m at 0.8 m/s = 10.0 s at 4 Hz, then the follower ends
  REQUIRE(fs::exists(maps / "hall_lidar.augmap"));
  CHECK(fs::exists(maps / "hall_lidar_slice.png"));

  const std::vector<std::string> tiny = {"vars.map_dir=" + maps.string(), "vars.start=" + kStart,
                                         "vars.goal=" + kGoal, "vars.rrt_iterations=500",
                                         "vars.rrt_time=60.0", "vars.radius=0.4"};
  for (const std::string planner : {"plan.richter", "plan.loco"}) {
    for (int seed : {1, 2}) {
      INFO(planner << " seed " << seed);
      std::vector<std::string> ov = tiny;
      ov.push_back("vars.planner=" + planner);
      ov.push_back("++seed=" + std::to_string(seed));
      const fs::path out = test::temp_dir("paper_global_" + planner + std::to_string(seed));
      const Graph g = build(src / "global_planning.yaml", ov, out);
      const RunResult r = run_graph(g);
      INFO(r.error);
      REQUIRE(r.ok);
      const auto metrics = nlohmann::json::parse(metrics_json(g, r));
      const auto rrt = values_of(metrics, "rrt");
      CHECK(rrt["success"].get<double>() == 1.0);
      CHECK(rrt["iterations"].get<double>() == 500);  // the iteration budget binds, not the clock
      // The lidar map is both the planning map and the ground truth: a planned trajectory can
      // not collide with the ground truth, so success is exactly the smoother's.
      const auto judge = values_of(metrics, "judge");
      // Richter's trajectory stays on the RRT* path's corridor here; loco moves the interior
      // waypoints in 3-D and may leave known space (reported as in_collision), so only its
      // determinism is asserted below (docs/results.md discusses its success rates).
      if (planner == "plan.loco") {
        if (judge["success"].get<double>() == 1.0) CHECK(judge["min_clearance_map"].get<double>() > 0.4);
        const Graph again = build(src / "global_planning.yaml", ov, test::temp_dir("paper_global_again"));
        CHECK(metrics_json(again, run_graph(again)) == metrics_json(g, r));
        continue;
      }
      CHECK(judge["success"].get<double>() == 1.0);
      CHECK(judge["collision_map"].get<double>() == 0.0);
      CHECK(judge["min_clearance_map"].get<double>() > 0.4);
      CHECK(judge["straight_line"].get<double>() == Approx(8.0156).epsilon(1e-4));
      CHECK(judge["path_length"].get<double>() >= 8.0156 - 1e-3);
      CHECK(judge["relative_length"].get<double>() < 1.1);  // open floor: nearly straight
      // Against the world's exact geometry the open leg keeps > 0.9 m everywhere.
      const auto world = values_of(metrics, "judge_world");
      CHECK(world["success"].get<double>() == 1.0);
      CHECK(world["collision_world"].get<double>() == 0.0);
      CHECK(world["min_clearance_world"].get<double>() > 0.9);
      CHECK(fs::exists(out / "trajectory.csv"));
      // Same config, same seed: the same numbers.
      const Graph again = build(src / "global_planning.yaml", ov, test::temp_dir("paper_global_again"));
      CHECK(metrics_json(again, run_graph(again)) == metrics_json(g, r));
    }
  }
}
