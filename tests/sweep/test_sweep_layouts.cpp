// augplan collect: the paper's table layouts (online, global, map_quality) and the Fig. 1-style
// trajectory plot, on small sweep folders written here the way `augplan sweep` writes them
// (sweep.json and cells.jsonl through the sweep library; metrics.json, DONE and FAILED by hand).
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "augplan_test_support.hpp"
#include "collect.hpp"
#include "layouts.hpp"
#include "plots.hpp"
#include "trajectory_plot.hpp"

#ifdef AUGPLAN_COLLECT_HAS_MAPS
#include "augplan/maps/map_io.hpp"
#endif

using namespace augplan;
using namespace augplan::sweep;
using nlohmann::json;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

std::vector<Cell> make_sweep(const fs::path& dir, const std::vector<Axis>& axes, int trials,
                             std::vector<std::string> fixed = {}) {
  SweepSpec s;
  s.grid.pipeline = "/pipelines/paper/test.yaml";
  s.grid.axes = axes;
  s.grid.fixed = std::move(fixed);
  s.grid.trials = trials;
  s.grid.seed = 1;
  s.grid.seed_given = true;
  const std::vector<Cell> cells = expand(s.grid);
  s.cells = static_cast<int>(cells.size());
  write_sweep(dir, s, cells);
  return cells;
}

// status: "done" (metrics.json + DONE), "failed" (FAILED, metrics only when records given), "missing".
void write_cell(const fs::path& dir, int index, const std::vector<json>& records, const std::string& status = "done") {
  const fs::path d = dir / std::to_string(index);
  if (status == "missing") return;
  if (!records.empty())
    test::write_file(d / "metrics.json", json{{"augplan_version", "0.1.0"}, {"status", "ok"}, {"records", json(records)}}.dump());
  if (status == "done")
    test::write_file(d / "DONE", json{{"status", "done"}, {"exit_code", 0}, {"wall_s", 1.0}}.dump());
  else
    test::write_file(d / "FAILED", json{{"status", "failed"}, {"reason", "signal 11 (Segmentation fault)"}, {"signal", 11}}.dump());
}

json planning(double success, double length, double rel, double time, const std::string& mode = "online") {
  return {{"stage", "judge"}, {"tick", 10}, {"time", 2.5},
          {"values", {{"goal_id", 1.0}, {"success", success}, {"reached", success}, {"path_length", length},
                      {"relative_length", rel}, {"time_s", time}, {"collision_world", 0.0}}},
          {"labels", {{"mode", mode}, {"failure", success > 0 ? "none" : "not_reached"}}}};
}
// A planner's own report: also has success and path_length, must not be counted.
json planner_report() {
  return {{"stage", "planner"}, {"tick", 0}, {"time", 0.0},
          {"values", {{"goal_id", 1.0}, {"success", 1.0}, {"path_length", 99.0}}}, {"labels", {{"status", "success"}}}};
}

std::string table_line(const std::string& md, const std::string& start) {
  const auto at = md.find("\n" + start);
  if (at == std::string::npos) return "(no line starting with '" + start + "')";
  const auto end = md.find('\n', at + 1);
  return md.substr(at + 1, end - at - 1);
}

}  // namespace

TEST_CASE("online layout: success n/N, path and time over the commonly successful trials", "[sweep][collect]") {
  const fs::path d = test::temp_dir("layout_online") / "s";
  const auto cells = make_sweep(d, {{"vars.sensor", {"ground_truth", "augmented", "sparse"}}, {"vars.pair", {"0", "1", "2"}}}, 1);
  REQUIRE(cells.size() == 9);  // index = sensor * 3 + pair
  const json fail = planning(0, 30, 3, 90);
  write_cell(d, 0, {planner_report(), planning(1, 10, 1.2, 20)});
  write_cell(d, 1, {planning(1, 12, 1.3, 24)});
  write_cell(d, 2, {fail});
  write_cell(d, 3, {planning(1, 11, 1.25, 22)});
  write_cell(d, 4, {planning(1, 14, 1.5, 30)});
  write_cell(d, 5, {planning(1, 9, 1.1, 15)});
  write_cell(d, 6, {planning(1, 13, 1.4, 26)});
  write_cell(d, 7, {fail});
  write_cell(d, 8, {}, "failed");  // crashed before writing a record: an unsuccessful trial

  // Only pair 0 succeeded with every sensor: path and time are pair 0's.
  const std::string md = layout_table(collect(d, false), "online", {});
  INFO(md);
  CHECK(table_line(md, "| sensor |") == "| sensor | Success (# - rate) | Path (abs - rel) | Time |");
  CHECK(table_line(md, "| ground_truth") == "| ground_truth | 2/3 - 67% [21–94 %] | 10.00 m - 1.20·d | 20.00 s |");
  CHECK(table_line(md, "| augmented") == "| augmented | 3/3 - 100% [44–100 %] | 11.00 m - 1.25·d | 22.00 s |");
  CHECK(table_line(md, "| sparse") == "| sparse | 1/3 - 33% [6–79 %] | 13.00 m - 1.40·d | 26.00 s |");
  CHECK_THAT(md, Contains("means over the 1 trial successful with every sensor"));
  CHECK_THAT(md, Contains("1 failed cells without a record count as unsuccessful trials"));
  CHECK_THAT(md, Contains("Records of stage `judge`"));

  // "sensor" names the axis vars.sensor too.
  LayoutOptions o;
  o.row_keys = {"sensor"};
  CHECK(table_line(layout_table(collect(d, false), "online", o), "| augmented") ==
        "| augmented | 3/3 - 100% [44–100 %] | 11.00 m - 1.25·d | 22.00 s |");

  // Partial results: with augmented's pair 0 not run yet, no trial is commonly successful.
  fs::remove(d / "3" / "DONE");
  const std::string partial = layout_table(collect(d, false), "online", {});
  INFO(partial);
  CHECK(table_line(partial, "| augmented") == "| augmented | 2/2 - 100% [34–100 %] | — | — |");
  CHECK(table_line(partial, "| ground_truth") == "| ground_truth | 2/3 - 67% [21–94 %] | — | — |");
  CHECK_THAT(partial, Contains("over the 0 trials"));
  CHECK_THAT(partial, Contains("1 missing"));

  // Two stages with eval.planning records: the user must choose.
  write_cell(d, 3, {planning(1, 11, 1.25, 22), [] { json j = planning(1, 5, 1, 5); j["stage"] = "judge2"; return j; }()});
  CHECK_THROWS_WITH(layout_table(collect(d, false), "online", {}), Contains("judge, judge2): choose one with --stage"));
  o.stage = "judge2";
  CHECK(table_line(layout_table(collect(d, false), "online", o), "| augmented") == "| augmented | 1/1 - 100% [21–100 %] | — | — |");
  CHECK_THROWS_WITH(layout_table(collect(d, false), "table4", {}), Contains("unknown layout 'table4'"));
}

TEST_CASE("online layout: world collisions by the nearest surface's material and the map there", "[sweep][collect]") {
  const fs::path d = test::temp_dir("layout_online_surfaces") / "s";
  const auto cells = make_sweep(d, {{"vars.sensor", {"ground_truth", "augmented"}}, {"vars.pair", {"0", "1", "2", "3"}}}, 1);
  REQUIRE(cells.size() == 8);
  const auto collision = [](const std::string& material, std::optional<double> map_distance) {
    json j = planning(0, 30, 3, 90);
    j["labels"]["failure"] = "collision_world";
    j["labels"]["closest_material"] = material;
    j["values"]["min_clearance_world"] = 0.2;
    if (map_distance) j["values"]["closest_map_distance"] = *map_distance;
    j["values"]["passing_clearance"] = 0.25;
    j["values"]["passing_map_distance"] = 0.4;  // the map flown on was wrong by 15 cm every time
    return j;
  };
  const auto ok = planning(1, 10, 1.2, 20);
  for (int i = 0; i < 4; ++i) write_cell(d, i, {ok});
  write_cell(d, 4, {collision("textureless", 0.45)});  // the map said 0.45 m where the truth was 0.2
  write_cell(d, 5, {collision("textureless", 0.22)});  // the map knew (within 5 cm)
  write_cell(d, 6, {collision("textured", std::nullopt)});
  write_cell(d, 7, {ok});
  const std::string md = layout_table(collect(d, false), "online", {});
  INFO(md);
  const auto at = md.find("\n## Collisions by surface\n");
  REQUIRE(at != std::string::npos);
  const std::string t = md.substr(at);
  CHECK(table_line(t, "| sensor") ==
        "| sensor | textured | textureless | map known there | map > true + 5 cm | passing: map > true + 5 cm |");
  CHECK(table_line(t, "| augmented") == "| augmented | 1 | 2 | 2 | 1 | 3 |");
  CHECK(table_line(t, "| ground_truth") == "| ground_truth | 0 | 0 | 0 | 0 | 0 |");
}

TEST_CASE("online layout: Wilson intervals, pairing with ground_truth, failure causes, per family", "[sweep][collect]") {
  const fs::path d = test::temp_dir("layout_online_stats") / "s";
  const auto cells = make_sweep(
      d, {{"vars.sensor", {"ground_truth", "augmented", "sparse"}}, {"vars.family", {"apartment", "office"}}, {"vars.pair", {"0", "1", "2"}}},
      1);
  REQUIRE(cells.size() == 18);  // index = (sensor * 2 + family) * 3 + pair
  const auto ok = planning(1, 10, 1.2, 20);
  const auto fail = [](const std::string& cause) {
    json j = planning(0, 30, 3, 90);
    j["labels"]["failure"] = cause;
    return j;
  };
  // ground_truth: fails office/2 only.
  for (int i = 0; i < 6; ++i) write_cell(d, i, {i == 5 ? fail("not_reached") : ok});
  // augmented: fails apartment/0 only (collision), succeeds where ground_truth failed.
  for (int i = 6; i < 12; ++i) write_cell(d, i, {i == 6 ? fail("collision_world") : ok});
  // sparse: succeeds on apartment/2 only; office/0 crashed without a record; office/2 not run yet.
  write_cell(d, 12, {fail("timeout")});
  write_cell(d, 13, {fail("collision_world")});
  write_cell(d, 14, {ok});
  write_cell(d, 15, {}, "failed");
  write_cell(d, 16, {fail("not_reached")});
  write_cell(d, 17, {}, "missing");

  const std::string md = layout_table(collect(d, false), "online", {});
  INFO(md);
  CHECK(table_line(md, "| ground_truth") == "| ground_truth | 5/6 - 83% [44–97 %] | 10.00 m - 1.20·d | 20.00 s |");
  CHECK(table_line(md, "| augmented") == "| augmented | 5/6 - 83% [44–97 %] | 10.00 m - 1.20·d | 20.00 s |");
  CHECK(table_line(md, "| sparse") == "| sparse | 1/5 - 20% [4–62 %] | 10.00 m - 1.20·d | 20.00 s |");
  CHECK_THAT(md, Contains("means over the 1 trial successful with every sensor"));
  CHECK_THAT(md, Contains("Success: successful / judged trials - rate [95 % Wilson score interval]."));

  // Paired with ground_truth: augmented b = 1 (apartment/0), c = 1 (office/2): p = 1. sparse on the
  // 5 trials both have (the crashed office/0 is an unsuccessful trial): b = 4, c = 0, p = 2/16.
  const auto paired_at = md.find("\n## Paired with ground_truth\n");
  REQUIRE(paired_at != std::string::npos);
  const std::string paired = md.substr(paired_at, md.find("\n## Failure causes") - paired_at);
  CHECK(table_line(paired, "| sensor") ==
        "| sensor | common trials | both ok | only ground_truth | only row | difference (points) | McNemar p |");
  CHECK(table_line(paired, "| augmented") == "| augmented | 6 | 4 | 1 | 1 | +0.0 | 1 |");
  CHECK(table_line(paired, "| sparse") == "| sparse | 5 | 1 | 4 | 0 | -80.0 | 0.125 |");
  CHECK(table_line(paired, "| ground_truth") == "(no line starting with '| ground_truth')");

  // Failure causes: the records' failure labels, run_failed for the crashed cell.
  const auto causes_at = md.find("\n## Failure causes\n");
  REQUIRE(causes_at != std::string::npos);
  const std::string causes = md.substr(causes_at, md.find("\n## Per family") - causes_at);
  CHECK(table_line(causes, "| sensor") == "| sensor | unsuccessful | collision_world | not_reached | run_failed | timeout |");
  CHECK(table_line(causes, "| ground_truth") == "| ground_truth | 1 | 0 | 1 | 0 | 0 |");
  CHECK(table_line(causes, "| augmented") == "| augmented | 1 | 1 | 0 | 0 | 0 |");
  CHECK(table_line(causes, "| sparse") == "| sparse | 4 | 1 | 1 | 1 | 1 |");

  // Per family: a success table per value of vars.family.
  const auto apartment_at = md.find("\n### family apartment\n"), office_at = md.find("\n### family office\n");
  REQUIRE(apartment_at != std::string::npos);
  REQUIRE(office_at != std::string::npos);
  const std::string apartment = md.substr(apartment_at, office_at - apartment_at), office = md.substr(office_at);
  CHECK(table_line(apartment, "| sensor") == "| sensor | Success (# - rate) |");
  CHECK(table_line(apartment, "| ground_truth") == "| ground_truth | 3/3 - 100% [44–100 %] |");
  CHECK(table_line(apartment, "| augmented") == "| augmented | 2/3 - 67% [21–94 %] |");
  CHECK(table_line(apartment, "| sparse") == "| sparse | 1/3 - 33% [6–79 %] |");
  CHECK(table_line(office, "| ground_truth") == "| ground_truth | 2/3 - 67% [21–94 %] |");
  CHECK(table_line(office, "| augmented") == "| augmented | 3/3 - 100% [44–100 %] |");
  CHECK(table_line(office, "| sparse") == "| sparse | 0/2 - 0% [0–66 %] |");

  // Rows by family: no ground_truth row to pair with, and no per-family tables of the row key.
  LayoutOptions o;
  o.row_keys = {"family"};
  const std::string by_family = layout_table(collect(d, false), "online", o);
  INFO(by_family);
  CHECK(table_line(by_family, "| apartment") == "| apartment | 6/9 - 67% [35–88 %] | 10.00 m - 1.20·d | 20.00 s |");
  CHECK(by_family.find("## Paired with") == std::string::npos);
  CHECK(by_family.find("## Per family") == std::string::npos);
  CHECK_THAT(by_family, Contains("## Failure causes"));
}

TEST_CASE("global layout: a table per pair, rows sensor x planner, columns radius, S / C / L", "[sweep][collect]") {
  const fs::path d = test::temp_dir("layout_global") / "s";
  const auto cells = make_sweep(d,
                                {{"vars.sensor", {"lidar", "augmented"}},
                                 {"vars.planner", {"plan.richter", "plan.loco"}},
                                 {"vars.pair", {"A", "B"}},
                                 {"vars.radius", {"0.25", "0.4"}}},
                                2);
  REQUIRE(cells.size() == 32);
  for (const auto& c : cells) {
    const bool lidar = c.values[0] == "lidar", b = c.values[2] == "B", small = c.values[3] == "0.25";
    // lidar always succeeds; augmented only on trial 0, and its failures collide with the world at R = 0.25.
    const bool ok = lidar || c.trial == 0;
    json r = planning(ok, (b ? 20 : 10) + c.trial, 1.1, 0, "trajectory");
    r["values"].erase("time_s");
    r["values"]["collision_world"] = !ok && small ? 1.0 : 0.0;
    const bool loco_b = c.values[0] == "augmented" && c.values[1] == "plan.loco" && b;
    if (loco_b && small) continue;                    // not run yet: the whole entry is missing
    if (loco_b && !small && c.trial == 1) continue;   // one trial missing
    write_cell(d, c.index, {r});
  }
  const std::string md = layout_table(collect(d, false), "global", {});
  INFO(md);
  const auto a = md.find("## pair A"), bpos = md.find("## pair B");
  REQUIRE(a != std::string::npos);
  REQUIRE(bpos != std::string::npos);
  const std::string ta = md.substr(a, bpos - a), tb = md.substr(bpos);
  CHECK(table_line(ta, "| sensor") == "| sensor | planner | radius = 0.25 (S / C / L) | radius = 0.4 (S / C / L) |");
  CHECK(table_line(ta, "| lidar | plan.richter") == "| lidar | plan.richter | 100.0 [34–100] / 0.0 [0–66] / 10.5 | 100.0 [34–100] / 0.0 [0–66] / 10.5 |");
  CHECK(table_line(ta, "| augmented | plan.richter") == "| augmented | plan.richter | 50.0 [9–91] / 50.0 [9–91] / 10.0 | 50.0 [9–91] / 0.0 [0–66] / 10.0 |");
  CHECK(table_line(ta, "| augmented | plan.loco") == "| augmented | plan.loco | 50.0 [9–91] / 50.0 [9–91] / 10.0 | 50.0 [9–91] / 0.0 [0–66] / 10.0 |");
  CHECK(table_line(tb, "| lidar | plan.loco") == "| lidar | plan.loco | 100.0 [34–100] / 0.0 [0–66] / 20.5 | 100.0 [34–100] / 0.0 [0–66] / 20.5 |");
  CHECK(table_line(tb, "| augmented | plan.loco") == "| augmented | plan.loco | — | 100.0 [21–100] / 0.0 [0–79] / 20.0 |");
  // Paired with lidar (the first sensor) on the same trials: augmented loses trial 1.
  const auto paired = md.find("## Paired with lidar");
  REQUIRE(paired != std::string::npos);
  const std::string pa = md.substr(paired, md.find("### pair B", paired) - paired), pb = md.substr(md.find("### pair B", paired));
  CHECK(table_line(pa, "| augmented | plan.richter") == "| augmented | plan.richter | -50.0 (p 1; 2) | -50.0 (p 1; 2) |");
  CHECK(table_line(pb, "| augmented | plan.loco") == "| augmented | plan.loco | — | +0.0 (p 1; 1) |");
  CHECK(pa.find("| lidar |") == std::string::npos);
  CHECK_THAT(md, Contains("Trials per entry: 1–2."));
  CHECK_THAT(md, Contains("29 done, 0 failed, 3 missing"));
}

TEST_CASE("map_quality layout: FP / FN / coverage / RMSE of the final evaluation per sensor", "[sweep][collect]") {
  const fs::path d = test::temp_dir("layout_map") / "s";
  const auto cells = make_sweep(d, {{"vars.sensor", {"sparse", "augmented"}}}, 2, {"vars.layout=four_rooms"});
  REQUIRE(cells.size() == 4);
  const auto rec = [](double fp, double fn, double cov, double rmse, bool summary) {
    json j = {{"stage", "quality"}, {"tick", 40}, {"time", 10.0},
              {"values", {{"fp_rate", fp}, {"fn_rate", fn}, {"coverage", cov}, {"rmse", rmse}, {"voxels", 1000.0}}},
              {"labels", {{"truth", "reference"}}}};
    if (summary) j["summary"] = true;
    return j;
  };
  // A periodic evaluation during the run, then the final one (summary): only the final counts.
  write_cell(d, 0, {rec(0.9, 0.9, 0.1, 0.5, false), rec(0.35, 0.217, 0.89, 0.035, true)});
  write_cell(d, 1, {rec(0.37, 0.217, 0.89, 0.035, true), rec(0.9, 0.9, 0.1, 0.5, false)});
  write_cell(d, 2, {rec(0.0073, 0.288, 0.99, 0.039, true)});
  write_cell(d, 3, {}, "missing");
  const std::string md = layout_table(collect(d, false), "map_quality", {});
  INFO(md);
  CHECK(table_line(md, "| sensor") == "| sensor | False Pos. | False Neg. | Coverage | RMSE | maps |");
  CHECK(table_line(md, "| sparse") == "| sparse | 36% | 21.7% | 89% | 35.0 mm | 2 |");
  CHECK(table_line(md, "| augmented") == "| augmented | 0.73% | 28.8% | 99% | 39.0 mm | 1 |");
  // A key that is not swept takes its value from the fixed overrides.
  LayoutOptions o;
  o.row_keys = {"vars.layout"};
  CHECK(table_line(layout_table(collect(d, false), "map_quality", o), "| four_rooms") ==
        "| four_rooms | 24.2% | 24.1% | 92.3% | 36.3 mm | 3 |");
}

TEST_CASE("trajectories are drawn per group over a blank grid in metres", "[sweep][collect]") {
  const fs::path d = test::temp_dir("traj_blank") / "s";
  const auto cells = make_sweep(d, {{"vars.sensor", {"raw", "augmented"}}}, 1);
  write_cell(d, 0, {planning(1, 10, 1, 10)});
  write_cell(d, 1, {planning(1, 10, 1, 10)});
  test::write_file(d / "0" / "flight.csv", "goal_id,t,x,y,z\n1,0,0,0,1\n1,1,5,0,1\n1,2,10,0,1\n");
  test::write_file(d / "1" / "trajectory.csv", "goal_id,t,x,y,z\n1,0,0,5,1.2\n1,1,10,5,1.2\n");
  test::write_file(d / "1" / "rrt_paths.csv", "goal_id,vertex,x,y,z\n1,0,50,50,50\n");  // another CSV: ignored
  const fs::path png = d / "collect" / "trajectories.png";
  const TrajectoryPlot p = plot_trajectories(collect(d, false), {}, png);
  REQUIRE(p.groups == std::vector<std::string>{"raw", "augmented"});
  CHECK(p.counts == std::vector<int>{1, 1});
  // Bounds x 0..10, y 0..5 plus a 1 m margin: 12 m over 900 px; 60 + 230 px and 40 + 45 px of margins.
  CHECK(p.pixels_per_metre == Approx(75.0));
  const cv::Mat img = cv::imread(png.string());
  REQUIRE(!img.empty());
  CHECK(img.cols == 1190);
  CHECK(img.rows == 610);
  CHECK(p.width == img.cols);
  const auto at = [&](double x, double y) {
    const auto q = p.pixel(x, y);
    return img.at<cv::Vec3b>(static_cast<int>(std::lround(q[1])), static_cast<int>(std::lround(q[0])));
  };
  const auto c0 = group_colour(0), c1 = group_colour(1);
  CHECK(at(2.5, 0) == cv::Vec3b(c0[0], c0[1], c0[2]));
  CHECK(at(7.5, 5) == cv::Vec3b(c1[0], c1[1], c1[2]));
  CHECK(at(5.5, 2.5) == cv::Vec3b(255, 255, 255));  // between them and off the 1 m grid lines: background

  write_cell(d, 0, {}, "done");
  test::write_file(d / "0" / "flight.csv", "goal_id,t,x,y,z\n1,0,0,0\n");
  CHECK_THROWS_WITH(plot_trajectories(collect(d, false), {}, png), Contains("flight.csv:2: expected goal_id,t,x,y,z"));
  fs::remove(d / "0" / "flight.csv");
  fs::remove(d / "1" / "trajectory.csv");
  CHECK_THROWS_WITH(plot_trajectories(collect(d, false), {}, png), Contains("no trajectory CSV"));
}

#ifdef AUGPLAN_COLLECT_HAS_MAPS
TEST_CASE("trajectories are drawn over the lightened ESDF slice of a map file", "[sweep][collect]") {
  using namespace augplan::maps;
  const fs::path d = test::temp_dir("traj_map") / "s";
  make_sweep(d, {{"vars.sensor", {"raw", "augmented"}}}, 1);
  write_cell(d, 0, {planning(1, 1, 1, 1)});
  test::write_file(d / "0" / "flight.csv", "goal_id,t,x,y,z\n0,0,0.1,0.45,0.45\n0,1,0.7,0.45,0.45\n");
  // One 8^3 block of 0.1 m voxels: distance 1 m everywhere except the x = 0 column (occupied).
  auto esdf = std::make_shared<EsdfBlock>();
  for (int z = 0; z < 8; ++z)
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x) {
        esdf->distance[local_index(x, y, z)] = x == 0 ? -0.05f : 1.0f;
        esdf->flags[local_index(x, y, z)] = kEsdfObserved;
      }
  MapInfo info;
  info.voxel_size = 0.1;
  info.max_distance = 2.0f;
  BlockMap blocks;
  blocks[BlockIndex{0, 0, 0}] = BlockPair{nullptr, esdf};
  save_map(MapSnapshot(info, blocks), d / "m.augmap");

  TrajectoryPlotOptions o;
  o.map_file = d / "m.augmap";
  const fs::path png = d / "collect" / "trajectories.png";
  const TrajectoryPlot p = plot_trajectories(collect(d, false), o, png);
  CHECK(p.slice_height == Approx(0.45));
  CHECK(p.pixels_per_metre == Approx(160.0));  // 16 pixels per voxel (the most)
  const cv::Mat img = cv::imread(png.string());
  REQUIRE(img.cols == 128 + 60 + 230);
  REQUIRE(img.rows == 128 + 40 + 45);
  const auto at = [&](double x, double y) {
    const auto q = p.pixel(x, y);
    return img.at<cv::Vec3b>(static_cast<int>(q[1]), static_cast<int>(q[0]));
  };
  const auto c0 = group_colour(0);
  CHECK(at(0.4, 0.45) == cv::Vec3b(c0[0], c0[1], c0[2]));
  // Background: the slice's colours blended 55 % with 45 % white (occupied black -> 115).
  CHECK(at(0.05, 0.6) == cv::Vec3b(115, 115, 115));
  cv::Mat level(1, 1, CV_8UC1, cv::Scalar(127)), jet;  // 1 m of 2 m max distance
  cv::applyColorMap(level, jet, cv::COLORMAP_JET);
  cv::addWeighted(jet, 0.55, cv::Mat(1, 1, CV_8UC3, cv::Scalar(255, 255, 255)), 0.45, 0, jet);
  CHECK(at(0.5, 0.1) == jet.at<cv::Vec3b>(0, 0));
}
#endif

TEST_CASE("bar plots: 0/1 metrics get 95 % Wilson intervals, others mean +- 1 std", "[sweep][collect]") {
  // 8 of 10: Wilson [0.490, 0.943] (hand-computed: centre 0.7167, half-width 0.2266).
  const Bar r = bar_of({1, 1, 1, 0, 1, 1, 1, 0, 1, 1});
  CHECK(r.rate);
  CHECK(r.value == Approx(0.8));
  CHECK(r.lo == Approx(0.4902).margin(1e-3));
  CHECK(r.hi == Approx(0.9433).margin(1e-3));
  const Bar m = bar_of({1.0, 2.0, 3.0});
  CHECK_FALSE(m.rate);
  CHECK(m.value == Approx(2.0));
  CHECK(m.hi - m.lo == Approx(2.0));  // +-1 sample std
}
