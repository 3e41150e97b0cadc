// End to end on an integrated map: pipelines/four_rooms_map.yaml flies the four_rooms
// tour and saves a TSDF/ESDF map; pipelines/global_planning.yaml plans on it with
// RRT* and judges every path against the map and the ground-truth world.
#include <catch2/catch.hpp>

#include "augplan_test_support.hpp"

using namespace augplan;

namespace {

const PluginRegistry& registry() {
  static PluginRegistry* reg = [] {
    auto* r = new PluginRegistry();
    for (const char* lib : {"sim", "motion", "maps", "rrt", "eval_planning", "trajectory"})
      r->load_library(std::string(AUGPLAN_BINARY_DIR "/lib/augplan/plugins/libaugplan_") + lib + ".so");
    return r;
  }();
  return *reg;
}

RunResult run(const char* pipeline, const std::filesystem::path& out, const std::vector<std::string>& overrides) {
  const std::filesystem::path file = std::filesystem::path(AUGPLAN_SOURCE_DIR) / "pipelines" / pipeline;
  BuildOptions opts;
  opts.output_dir = out;
  return run_graph(build_graph(load_pipeline(file, overrides), file, registry(), opts));
}

}  // namespace

TEST_CASE("four_rooms: mapped tour, then RRT* on the saved map, judged against the world", "[eval_planning][pipeline]") {
  const auto dir = augplan::test::temp_dir("global_pipeline");
  const RunResult mapping = run("four_rooms_map.yaml", dir, {"~map.params.slice_png"});
  INFO(mapping.error);
  REQUIRE(mapping.ok);
  REQUIRE(std::filesystem::exists(dir / "four_rooms.apmap"));

  const RunResult r = run("global_planning.yaml", dir,
                          {"vars.map_file=" + (dir / "four_rooms.apmap").string(), "rrt.params.max_iterations=8000"});
  INFO(r.error);
  REQUIRE(r.ok);
  int trials = 0;
  for (const auto& rec : r.records) {
    if (rec.stage != "eval") continue;
    ++trials;
    const Metrics& m = *rec.metrics;
    INFO("goal " << *m.value("goal_id"));
    CHECK(*m.value("success") == 1.0);
    CHECK(*m.value("collision_map") == 0.0);
    CHECK(*m.value("collision_world") == 0.0);
    // The map's ESDF is conservative here: ground-truth clearance at least the radius minus a voxel.
    CHECK(*m.value("min_clearance_world") > 0.3 - 0.1);
    CHECK(*m.value("relative_length") >= 1.0);
    CHECK(*m.value("relative_length") < 1.6);
  }
  CHECK(trials == 3);
  CHECK(std::filesystem::exists(dir / "rrt_paths.csv"));
  // Richter's trajectories through the same paths: judged separately, with a flight time.
  int smoothed = 0, smoothed_ok = 0;
  for (const auto& rec : r.records) {
    if (rec.stage != "judge") continue;
    ++smoothed;
    smoothed_ok += *rec.metrics->value("success") == 1.0;
    if (*rec.metrics->value("success") == 1.0) CHECK(*rec.metrics->value("time_s") > 0.0);
  }
  CHECK(smoothed == 3);
  CHECK(smoothed_ok >= 2);
  CHECK(std::filesystem::exists(dir / "trajectories.csv"));
}
