// In-process pipelines with the built plugins: 7-Scenes -> TUM writer -> TUM reader,
// comparing every value with the original frames; run-time error handling.
#include <catch2/catch.hpp>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>

#include "augplan/messages.hpp"
#include "dataset_test_support.hpp"
#include "augplan/datasets/readers.hpp"

using namespace augplan;
using namespace augplan::datasets;
using augplan::test::params_for;
using augplan::test::run_yaml;
using augplan::test::shared_data;
using augplan::test::TempDir;
using Catch::Matchers::Contains;

namespace {
namespace fs = std::filesystem;

// Test sink: keeps every packet it receives, per tick.
struct Collected {
  std::vector<std::shared_ptr<const DepthImage>> depth;
  std::vector<std::shared_ptr<const RgbImage>> rgb;
  std::vector<std::shared_ptr<const Pose>> pose;
  std::vector<std::shared_ptr<const CameraInfo>> info;
  std::vector<std::int64_t> ticks;
};
Collected* g_collected = nullptr;

class Collector final : public Stage {
 public:
  explicit Collector(StageContext&) {}
  void process(Io& io) override {
    g_collected->ticks.push_back(io.tick());
    if (auto d = io.input<DepthImage>("depth")) g_collected->depth.push_back(d);
    if (auto r = io.input<RgbImage>("rgb")) g_collected->rgb.push_back(r);
    if (auto p = io.input<Pose>("pose")) g_collected->pose.push_back(p);
    if (auto i = io.input<CameraInfo>("info")) g_collected->info.push_back(i);
  }
};

StageSpec collector_spec() {
  return StageSpec::of<Collector>("test.collect", "collects packets")
      .optional_input<DepthImage>("depth", "")
      .optional_input<RgbImage>("rgb", "")
      .optional_input<Pose>("pose", "")
      .optional_input<CameraInfo>("info", "");
}

void registry_with_plugins(PluginRegistry& reg) {
  augplan::test::load_plugins(reg, {"datasets"});
  reg.add_builtin("test", {collector_spec()});
}

const char* kCollect = R"(
  sink:
    type: test.collect
    inputs: {depth: src.depth, rgb: src.rgb, pose: src.pose, info: src.info}
)";

double mean_ms(const RunResult& r, const std::string& stage) {
  for (const auto& t : r.timings)
    if (t.name == stage) return t.mean_s * 1e3;
  return -1;
}

}  // namespace

TEST_CASE("pipeline: dataset.7scenes -> dataset.tum_writer -> dataset.tum round trip", "[datasets][pipeline]") {
  AUGPLAN_REQUIRE_SHARED_DATA();
  PluginRegistry reg;
  registry_with_plugins(reg);
  TempDir tmp("pipe_rt");
  const std::string seven = (shared_data() / "7scenes_redkitchen_50").string();
  const fs::path tum = tmp / "out" / "recorded";

  // 1) Record frames 150, 153, ..., 162 (5 frames).
  Collected original;
  g_collected = &original;
  const RunResult rec = run_yaml(reg, tmp.path(), std::string(R"(
clock: {dt: 0.1}
stages:
  src:
    type: dataset.7scenes
    params: {folder: ")") + seven + R"(", stride: 3, max_frames: 5}
  rec:
    type: dataset.tum_writer
    inputs: {depth: src.depth, rgb: src.rgb, pose: src.pose, info: src.info}
    params: {folder: recorded}
)" + kCollect);
  REQUIRE(rec.ok);
  CHECK(rec.stop_reason == "all sources ended");
  CHECK(rec.ticks == 5);  // one frame per tick, end_of_stream in the tick of the last frame
  REQUIRE(original.depth.size() == 5);
  CHECK(original.ticks == std::vector<std::int64_t>{0, 1, 2, 3, 4});
  CHECK(original.depth[2]->stamp == Approx(0.2));
  std::printf("dataset.7scenes: %.2f ms/frame (640x480 colour + depth + pose), tum_writer: %.2f ms/frame\n",
              mean_ms(rec, "src"), mean_ms(rec, "rec"));

  for (const char* f : {"rgb.txt", "depth.txt", "groundtruth.txt", "camera.yaml", "depth/0.100000.png", "rgb/0.400000.png"})
    CHECK(fs::exists(tum / f));
  for (const auto& e : fs::recursive_directory_iterator(tum))  // no temporary files left behind
    CHECK(e.path().string().find(".tmp.") == std::string::npos);
  const cv::Mat png = cv::imread((tum / "depth/0.000000.png").string(), cv::IMREAD_UNCHANGED);
  CHECK(png.type() == CV_16UC1);
  CHECK(png.at<std::uint16_t>(240, 320) == 1556 * 5);  // 1.556 m at 5000 units/m

  // 2) Read the recording back.
  Collected back;
  g_collected = &back;
  TempDir tmp2("pipe_rt2");
  const RunResult rd = run_yaml(reg, tmp2.path(), std::string(R"(
clock: {dt: 0.1}
stages:
  src:
    type: dataset.tum
    params: {folder: ")") + tum.string() + R"(", stamps: dataset}
)" + kCollect);
  REQUIRE(rd.ok);
  REQUIRE(back.depth.size() == 5);
  REQUIRE(back.rgb.size() == 5);
  REQUIRE(back.pose.size() == 5);
  std::printf("dataset.tum: %.2f ms/frame\n", mean_ms(rd, "src"));

  for (std::size_t i = 0; i < 5; ++i) {
    CAPTURE(i);
    CHECK(back.depth[i]->stamp == Approx(original.depth[i]->stamp));
    const auto& a = original.depth[i]->depth;
    const auto& b = back.depth[i]->depth;
    REQUIRE(a.same_size(b));
    float worst = 0;
    for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, std::abs(a.storage()[k] - b.storage()[k]));
    CHECK(worst <= 0.0001f + 1e-6f);  // half a 0.2 mm step
    CHECK(back.rgb[i]->image == original.rgb[i]->image);  // PNG is lossless
    const Eigen::Matrix4d d = back.pose[i]->T_parent_child.matrix() - original.pose[i]->T_parent_child.matrix();
    CHECK(d.cwiseAbs().maxCoeff() < 1e-6);
    CHECK(back.pose[i]->child_frame_id == "camera");
    CHECK(back.info[i]->fx == 585.0);  // from camera.yaml
    CHECK(back.info[i]->cx == 320.0);
    CHECK(back.info[i]->width == 640);
  }
  // Frame 153's pose came through the whole chain.
  CHECK(back.pose[1]->T_parent_child.translation().x() ==
        Approx(original.pose[1]->T_parent_child.translation().x()).margin(1e-9));
}

TEST_CASE("pipeline: resized 7-Scenes frames carry consistent intrinsics", "[datasets][pipeline]") {
  AUGPLAN_REQUIRE_SHARED_DATA();
  PluginRegistry reg;
  registry_with_plugins(reg);
  TempDir tmp("pipe_resize");
  Collected got;
  g_collected = &got;
  const RunResult r = run_yaml(reg, tmp.path(), std::string(R"(
stages:
  src:
    type: dataset.7scenes
    params: {folder: ")") + (shared_data() / "7scenes_redkitchen_50").string() +
                                                     R"(", max_frames: 2, width: 256, height: 192,
             world_transform: [1, 2, 3, 0, 0, 0, 1], stamps: dataset}
)" + kCollect);
  REQUIRE(r.ok);
  REQUIRE(got.info.size() == 2);
  CHECK(got.depth[0]->depth.width() == 256);
  CHECK(got.rgb[0]->image.height() == 192);
  CHECK(got.info[0]->fx == Approx(585.0 * 0.4));
  CHECK(got.info[0]->cx == Approx((320.0 + 0.5) * 0.4 - 0.5));
  // world_transform pre-multiplies the dataset poses; stamps: dataset = frame number / 30 Hz.
  REQUIRE(got.pose.size() == 2);
  CHECK((got.pose[0]->T_parent_child.translation() - Eigen::Vector3d(1 - 0.91287065, 2 - 0.34388667, 3 + 0.75986093))
            .norm() < 1e-9);
  CHECK(got.depth[0]->stamp == Approx(150 / 30.0));
  CHECK(got.depth[1]->stamp == Approx(151 / 30.0));
  std::printf("dataset.7scenes with resize to 256x192: %.2f ms/frame\n", mean_ms(r, "src"));
}

TEST_CASE("pipeline: validation errors name the stage and key, run-time errors fail or skip", "[datasets][pipeline]") {
  PluginRegistry reg;
  registry_with_plugins(reg);
  TempDir tmp("pipe_err");
  const fs::path data = tmp / "seq";
  fs::create_directories(data);
  for (int i = 0; i < 4; ++i) {
    char stem[32];
    std::snprintf(stem, sizeof stem, "frame-%06d", i);
    REQUIRE(cv::imwrite((data / (std::string(stem) + ".depth.png")).string(), cv::Mat(48, 64, CV_16UC1, cv::Scalar(1500))));
    REQUIRE(cv::imwrite((data / (std::string(stem) + ".color.png")).string(), cv::Mat(48, 64, CV_8UC3, cv::Scalar(9))));
  }
  const std::string head = std::string("stages:\n  src:\n    type: dataset.7scenes\n    params: {folder: \"") +
                           data.string() + "\", poses: false";

  SECTION("check hook error at build time") {
    try {
      run_yaml(reg, tmp.path(), std::string("stages:\n  src:\n    type: dataset.7scenes\n    params: {folder: \"") +
                                    data.string() + "\"}\n" + kCollect);
      FAIL("expected a ConfigError");
    } catch (const ConfigError& e) {
      CHECK_THAT(std::string(e.what()), Contains("stage 'src'") && Contains("folder") &&
                                            Contains("frame-000000.pose.txt: missing pose file"));
    }
  }
  SECTION("a corrupt frame while running: fail names the file") {
    augplan::test::write_text(data / "frame-000002.depth.png", "\x89PNG\r\n\x1a\n garbage");
    Collected got;
    g_collected = &got;
    const RunResult r = run_yaml(reg, tmp.path(), head + "}\n" + kCollect);
    CHECK_FALSE(r.ok);
    CHECK_THAT(r.error, Contains("stage 'src'") && Contains("frame-000002.depth.png: cannot decode"));
    CHECK(got.depth.size() == 2);
  }
  SECTION("a corrupt frame while running: skip plays the others") {
    augplan::test::write_text(data / "frame-000002.depth.png", "\x89PNG\r\n\x1a\n garbage");
    Collected got;
    g_collected = &got;
    const RunResult r = run_yaml(reg, tmp.path(), head + ", on_error: skip}\n" + kCollect);
    CHECK(r.ok);
    CHECK(got.depth.size() == 3);
    CHECK(got.depth[2]->depth.at(1, 1) == Approx(1.5f));
    CHECK(got.pose.empty());  // poses: false
  }
}
