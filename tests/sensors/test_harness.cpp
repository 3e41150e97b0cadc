// sensor.lidar through the stage runner on the analytic box room: a full revolution, every
// return on a surface (no range noise), the cloud placed at the pose.
#include <catch2/catch.hpp>

#include <cmath>

#include "augplan/messages.hpp"
#include "augplan/testing/box_room.hpp"
#include "augplan/testing/stage_runner.hpp"

using namespace augplan;
using augplan::testing::StageRunner;
using augplan::testing::StageSetup;

TEST_CASE("harness: sensor.lidar returns lie on the box room's surfaces", "[sensors][harness]") {
  StageRunner runner(StageSetup("sensor.lidar").param("range_noise", 0.0).param("horizontal_resolution", 1.0));
  auto world = std::make_shared<WorldHandle>();
  world->world = std::make_shared<const testing::BoxRoom>(testing::box(-5, -4, -3, 5, 4, 3));
  runner.feed("world", world);  // latched: fed once
  for (int k = 0; k < 2; ++k) {
    auto pose = std::make_shared<Pose>();
    pose->T_parent_child.translation() = Eigen::Vector3d(0.5 * k, 0.25, 0.0);
    runner.feed("pose", pose);
    runner.tick();
    const auto cloud = runner.output<PointCloud>("cloud");
    REQUIRE(cloud);
    CHECK(cloud->points.size() == 16u * 360u);  // a closed room: every ray returns
    CHECK(cloud->T_world_sensor.translation().isApprox(pose->T_parent_child.translation()));
    double worst = 0;
    for (const auto& p : cloud->points)
      worst = std::max(worst, std::abs(world->world->signed_distance(cloud->T_world_sensor * p.cast<double>())));
    CHECK(worst < 1e-4);
  }
}
