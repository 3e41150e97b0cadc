// One scenario for every map backend's stage, run through the stage runner: three depth frames
// of the analytic box room's +x wall integrated into a map whose free space, surfaces and
// distances must match the room (tests/maps and tests/maps_octomap run it on their backend).
#pragma once

#include <catch2/catch.hpp>

#include <memory>
#include <string>

#include "augplan/messages.hpp"
#include "augplan/testing/box_room.hpp"
#include "augplan/testing/render_depth.hpp"
#include "augplan/testing/stage_runner.hpp"

namespace augplan::test {

/// Runs `setup` (a map stage with inputs info, depth, pose and output map) on the box room and
/// checks the map it emits; `backend` is MapQuery::backend(), `count_metric` a metric that
/// must be positive after integration.
inline void check_map_stage_on_box_room(augplan::testing::StageSetup setup, const std::string& backend,
                                        const std::string& count_metric) {
  using augplan::testing::StageRunner;
  const augplan::testing::BoxRoom room(augplan::testing::box(-3, -3, 0, 3, 3, 3));
  auto info = std::make_shared<CameraInfo>();
  info->width = 64, info->height = 48, info->fx = info->fy = 40, info->cx = 31.5, info->cy = 23.5;
  StageRunner mapper(std::move(setup));
  mapper.feed("info", info);  // latched
  for (int k = 0; k < 3; ++k) {
    auto pose = std::make_shared<Pose>();
    pose->T_parent_child.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // looking along world +x
    pose->T_parent_child.translation() = Eigen::Vector3d(0, 0.2 * k, 1.5);
    auto depth = std::make_shared<DepthImage>();
    depth->depth = augplan::testing::render_depth(room, *info, pose->T_parent_child);
    mapper.feed("depth", depth);
    mapper.feed("pose", pose);
    mapper.tick();
  }
  const auto handle = mapper.output<MapHandle>("map");
  REQUIRE(handle);
  const MapQuery& map = *handle->map;
  CHECK(map.backend() == backend);
  CHECK(map.state({1.5, 0.2, 1.5}) == VoxelState::Free);      // between the camera and the wall
  CHECK(map.state({3.05, 0.2, 1.5}) == VoxelState::Occupied);  // just behind the wall's face
  CHECK(map.observed_state({-2.0, 0.2, 1.5}) == VoxelState::Unknown);  // behind the camera
  const auto d = map.distance({2.0, 0.2, 1.5});
  REQUIRE(d);
  CHECK(d->distance == Approx(1.0).margin(0.15));
  CHECK(*mapper.metric(count_metric) > 0);
  CHECK(mapper.outputs<MapHandle>("map").size() == 3);
}

}  // namespace augplan::test
