// sim.rgbd_camera through the stage runner on the analytic box room (the generic WorldModel
// render path): its depth equals the exact pinhole rendering, its materials the room's.
#include <catch2/catch.hpp>

#include <cmath>

#include "augplan/messages.hpp"
#include "augplan/testing/box_room.hpp"
#include "augplan/testing/render_depth.hpp"
#include "augplan/testing/stage_runner.hpp"

using namespace augplan;
using augplan::testing::StageRunner;
using augplan::testing::StageSetup;

TEST_CASE("harness: sim.rgbd_camera renders the exact depth of the box room", "[sim][harness]") {
  testing::BoxRoom room(testing::box(-3, -2, 0, 3, 2, 3), testing::uniform_walls(Material::Textured));
  room.add_box({1.5, -0.5, 0}, {2.0, 0.5, 1.5}, Material::Textureless);
  auto world = std::make_shared<WorldHandle>();
  world->world = std::make_shared<const testing::BoxRoom>(room);

  StageRunner camera(StageSetup("sim.rgbd_camera").param("width", 40).param("height", 30).param("hfov_deg", 70.0)
                         .param("pose_frame", "optical"));
  camera.feed("world", world);
  auto pose = std::make_shared<Pose>();
  pose->T_parent_child.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // optical z = world +x, x = -y, y = -z
  pose->T_parent_child.translation() = Eigen::Vector3d(-1, 0, 1.2);
  camera.feed("pose", pose);
  camera.tick();

  const auto depth = camera.output<DepthImage>("depth");
  const auto info = camera.output<CameraInfo>("info");
  REQUIRE(depth);
  REQUIRE(info);
  CHECK(info->width == 40);
  CHECK(camera.output<Pose>("pose")->T_parent_child.isApprox(pose->T_parent_child));
  const Image<float> exact = testing::render_depth(room, *info, pose->T_parent_child);
  double worst = 0;
  std::size_t holes = 0;
  for (std::size_t i = 0; i < exact.size(); ++i) {
    holes += exact.data()[i] > 0 ? 0 : 1;
    worst = std::max(worst, std::abs(double(depth->depth.data()[i]) - exact.data()[i]));
  }
  CHECK(holes == 0);  // a closed room: every pixel sees a surface
  CHECK(worst < 1e-3);
  // The centre ray hits the box's face at x = 1.5: 2.5 m ahead, textureless.
  CHECK(depth->depth.at(20, 15) == Approx(2.5).margin(1e-3));
  const auto labels = camera.output<LabelImage>("material");
  CHECK(labels->labels.at(20, 15) == static_cast<std::uint16_t>(Material::Textureless));
  CHECK(labels->labels.at(0, 0) == static_cast<std::uint16_t>(Material::Textured));
}
