// pipelines/camera_flight.yaml end to end: four_rooms + path follower + camera + raw sensor +
// panels + TUM writer, then the recording is read back by dataset.tum.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "pipeline_test_support.hpp"

using namespace augplan;
namespace fs = std::filesystem;

namespace {
Graph build(const fs::path& file, const std::vector<std::string>& overrides, const fs::path& out) {
  return test::build_pipeline(file, overrides, out);
}
std::size_t data_lines(const fs::path& index) {
  std::istringstream in(test::read_file(index));
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') ++n;
  return n;
}
}  // namespace

TEST_CASE("camera_flight: world, follower, camera, raw sensor, panels and TUM recording", "[pipelines]") {
  const fs::path out = test::temp_dir("camera_flight");
  const fs::path pipeline = AUGPLAN_SOURCE_DIR "/pipelines/camera_flight.yaml";
  const Graph g = build(pipeline, {"++clock.duration=3.0"}, out);
  RunOptions opts;
  opts.threads = 2;
  const RunResult r = run_graph(g, opts);
  REQUIRE(r.ok);
  CHECK(r.ticks == 12);

  // The raw sensor's summary: real failure modes happened, most of the image still measured.
  const auto metrics = nlohmann::json::parse(metrics_json(g, r));
  const nlohmann::json* raw = nullptr;
  for (const auto& rec : metrics["records"])
    if (rec["stage"] == "raw" && rec.value("summary", false)) raw = &rec;
  REQUIRE(raw);
  const auto& v = (*raw)["values"];
  CHECK(v["frames"].get<double>() == 12);
  CHECK(v["valid_fraction"].get<double>() > 0.3);
  CHECK(v["valid_fraction"].get<double>() < 0.95);
  CHECK(v["textureless_fraction"].get<double>() > 0.0);
  CHECK(v["flying_fraction"].get<double>() > 0.0);

  // Files: panels at ticks 0 and 10, a complete TUM folder.
  CHECK(fs::exists(out / "panels/panel_000000.png"));
  CHECK(fs::exists(out / "panels/panel_000010.png"));
  CHECK(data_lines(out / "tum_raw/depth.txt") == 12);
  CHECK(data_lines(out / "tum_raw/rgb.txt") == 12);
  CHECK(data_lines(out / "tum_raw/groundtruth.txt") == 12);

  // Same config, same seed, one thread: identical metrics.
  CHECK(metrics_json(g, run_graph(build(pipeline, {"++clock.duration=3.0"}, test::temp_dir("camera_flight_2")))) ==
        metrics_json(g, r));

  // The recording plays back through the TUM reader, frame for frame.
  const fs::path replay = test::write_file(out / "replay.yaml", R"(
stages:
  tum: {type: dataset.tum, params: {folder: tum_raw}}
  rec: {type: core.recorder, inputs: {in: tum.depth}, params: {file: depth.aprec}}
)");
  const RunResult back = run_graph(build(replay, {}, out));
  REQUIRE(back.ok);
  CHECK(back.ticks == 12);
  CHECK(fs::file_size(out / "depth.aprec") > 12u * 320 * 240 * 4);
}
