// core.recorder and core.replay through the stage runner: what is recorded plays back packet
// for packet, and the recording appears only when finish() completes it.
#include <catch2/catch.hpp>

#include <filesystem>

#include "augplan/messages.hpp"
#include "augplan/testing/stage_runner.hpp"
#include "augplan_test_support.hpp"

using namespace augplan;
using augplan::testing::StageRunner;
using augplan::testing::StageSetup;

TEST_CASE("harness: core.recorder then core.replay gives the packets back", "[core][harness]") {
  const auto dir = test::temp_dir("core_harness");
  const auto file = dir / "poses.aprec";
  {
    StageRunner recorder(StageSetup("core.recorder").input_type<Pose>("in").param("file", "poses.aprec").output_dir(dir));
    for (int k = 0; k < 3; ++k) {
      auto pose = std::make_shared<Pose>();
      pose->stamp = 0.1 * k;
      pose->T_parent_child.translation() = Eigen::Vector3d(k, 2.0 * k, 1.5);
      recorder.feed("in", pose);
      recorder.tick();
    }
    CHECK_FALSE(std::filesystem::exists(file));  // written atomically at the end
    CHECK(recorder.finish().ok);
  }
  REQUIRE(std::filesystem::exists(file));

  StageRunner replay(StageSetup("core.replay").param("file", file).param("timing", "ticks"));
  for (int k = 0; k < 3; ++k) {
    replay.tick();
    const auto pose = replay.output<Pose>("out");
    REQUIRE(pose);
    CHECK(pose->stamp == Approx(0.1 * k));
    CHECK(pose->T_parent_child.translation() == Eigen::Vector3d(k, 2.0 * k, 1.5));
  }
  CHECK_FALSE(replay.ended());
  replay.tick();  // the recording is exhausted: the stage ends its stream
  CHECK_FALSE(replay.output<Pose>("out"));
  CHECK(replay.ended());
}
