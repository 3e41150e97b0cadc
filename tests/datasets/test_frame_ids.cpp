// Readers say whether their colour is registered to the depth by frame ids (ROS convention):
// depth is always "camera"; colour is "camera" when registered, "colour_camera" when not
// (7-Scenes, NYU raw), and colour_registered overrides the reader's default.
#include <catch2/catch.hpp>

#include <filesystem>

#include "augplan/messages.hpp"
#include "augplan/testing/stage_runner.hpp"

using namespace augplan;
using augplan::testing::StageRunner;
using augplan::testing::StageSetup;
namespace fs = std::filesystem;

namespace {

const fs::path kData = fs::path(AUGPLAN_SHARED_DATA).lexically_normal();

// Frame ids of the first frame's rgb and depth.
std::pair<std::string, std::string> frame_ids(StageSetup setup) {
  StageRunner runner(std::move(setup));
  runner.tick();
  const auto rgb = runner.output<RgbImage>("rgb");
  const auto depth = runner.output<DepthImage>("depth");
  REQUIRE(rgb);
  REQUIRE(depth);
  return {rgb->frame_id, depth->frame_id};
}

}  // namespace

TEST_CASE("frame ids: 7-Scenes colour is unregistered by default, overridable", "[datasets][frame_id]") {
  if (!fs::exists(kData / "7scenes_redkitchen_50")) {
    WARN("skipped: shared data folder " << kData << " is absent");
    return;
  }
  auto setup = [&] {
    return StageSetup("dataset.7scenes").param("folder", (kData / "7scenes_redkitchen_50").string()).param("poses", false);
  };
  CHECK(frame_ids(setup()) == std::pair<std::string, std::string>{"colour_camera", "camera"});
  CHECK(frame_ids(setup().param("colour_registered", true)) == std::pair<std::string, std::string>{"camera", "camera"});
}

TEST_CASE("frame ids: TUM and file-list colour is registered by default, NYU raw colour is not", "[datasets][frame_id]") {
  const fs::path samples = kData / "open3d_rgbd_samples" / "other_formats";
  if (!fs::exists(samples)) {
    WARN("skipped: shared data folder " << kData << " is absent");
    return;
  }
  auto frames = [&] {
    return StageSetup("dataset.frames")
        .param("folder", samples.string())
        .param("rgb", {std::string("TUM_color.png")})
        .param("depth", {std::string("TUM_depth.png")});
  };
  CHECK(frame_ids(frames()) == std::pair<std::string, std::string>{"camera", "camera"});
  CHECK(frame_ids(frames().param("colour_registered", false)) ==
        std::pair<std::string, std::string>{"colour_camera", "camera"});
  const auto nyu = StageSetup("dataset.nyu_raw")
                       .param("folder", samples.string())
                       .param("rgb", {std::string("NYU_color.ppm")})
                       .param("depth", {std::string("NYU_depth.pgm")});
  CHECK(frame_ids(nyu) == std::pair<std::string, std::string>{"colour_camera", "camera"});
  if (fs::exists(kData / "tum_fr1_rpy_subset")) {
    const auto tum = StageSetup("dataset.tum").param("folder", (kData / "tum_fr1_rpy_subset").string()).param("max_frames", 1);
    CHECK(frame_ids(tum) == std::pair<std::string, std::string>{"camera", "camera"});
  }
}
