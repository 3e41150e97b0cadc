// dataset.tum_writer through the stage runner: one depth file and one groundtruth line per
// frame, the index files written at finish().
#include <catch2/catch.hpp>

#include <filesystem>
#include <sstream>

#include "augplan/messages.hpp"
#include "augplan/testing/stage_runner.hpp"
#include "augplan_test_support.hpp"

using namespace augplan;
using augplan::testing::StageRunner;
using augplan::testing::StageSetup;
namespace fs = std::filesystem;

namespace {
std::vector<std::string> data_lines(const fs::path& file) {
  std::istringstream in(test::read_file(file));
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') out.push_back(line);
  return out;
}
}  // namespace

TEST_CASE("harness: dataset.tum_writer writes a TUM folder", "[datasets][harness]") {
  const fs::path dir = test::temp_dir("tum_harness");
  {
    StageRunner writer(StageSetup("dataset.tum_writer").param("folder", "tum").output_dir(dir));
    for (int k = 0; k < 2; ++k) {
      auto depth = std::make_shared<DepthImage>();
      depth->stamp = 1.0 + 0.5 * k;
      depth->depth = Image<float>(8, 6, 1, 2.0f);
      auto pose = std::make_shared<Pose>();
      pose->stamp = depth->stamp;
      pose->T_parent_child.translation() = Eigen::Vector3d(1, 2, 3 + k);
      writer.feed("depth", depth);
      writer.feed("pose", pose);
      writer.tick();
    }
    CHECK_FALSE(fs::exists(dir / "tum" / "depth.txt"));  // the index files come at the end
    CHECK(writer.finish().ok);
  }
  const auto depth_lines = data_lines(dir / "tum" / "depth.txt");
  REQUIRE(depth_lines.size() == 2);
  const auto gt = data_lines(dir / "tum" / "groundtruth.txt");
  REQUIRE(gt.size() == 2);
  for (int k = 0; k < 2; ++k) {
    std::istringstream d(depth_lines[k]);
    std::string stem, file;
    d >> stem >> file;
    CHECK(std::stod(stem) == Approx(1.0 + 0.5 * k));
    CHECK(fs::exists(dir / "tum" / file));
    std::istringstream g(gt[k]);
    double t, x, y, z;
    g >> t >> x >> y >> z;
    CHECK(t == Approx(1.0 + 0.5 * k));
    CHECK(Eigen::Vector3d(x, y, z) == Eigen::Vector3d(1, 2, 3 + k));
  }
}
