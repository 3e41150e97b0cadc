// Map files (round trip, bad files), mesh export and ESDF slice images.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "augplan/maps/map_io.hpp"
#include "augplan/maps/tsdf_esdf_mapper.hpp"
#include "augplan_test_support.hpp"
#include "scenes.hpp"

using namespace augplan;
using namespace augplan::maps;
using namespace maps_test;
using Catch::Matchers::Contains;

namespace {
std::shared_ptr<const MapSnapshot> sphere_map(double vs = 0.1) {
  MapperConfig c;
  c.voxel_size = vs;
  c.truncation = 3 * vs;
  c.occupied_sphere_radius = 0;
  TsdfEsdfMapper m(c);
  const Camera cam;
  for (const auto& T : loop_poses(6)) {
    const auto depth = render(sphere_scene, cam, T);
    m.integrate_depth(frame(depth, cam, T));
  }
  m.update_esdf(std::nullopt);
  return m.snapshot();
}
}  // namespace

TEST_CASE("map files round-trip and bad files give clear errors", "[maps][files]") {
  const auto dir = test::temp_dir("maps_files");
  const auto map = sphere_map();
  save_map(*map, dir / "m.apmap");
  const auto loaded = load_map(dir / "m.apmap");
  CHECK(loaded->block_count() == map->block_count());
  CHECK(loaded->resolution() == map->resolution());
  CHECK(serialize_map(*loaded) == serialize_map(*map));
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0, 0, 1.2), Eigen::Vector3d(1.5, 0.5, 0.5), Eigen::Vector3d(-1, 1, 2)}) {
    CHECK(loaded->state(p) == map->state(p));
    const auto a = loaded->distance(p), b = map->distance(p);
    REQUIRE(bool(a) == bool(b));
    if (a) CHECK(a->distance == b->distance);
  }
  const std::string bytes = serialize_map(*map);
  test::write_file(dir / "trunc.apmap", bytes.substr(0, bytes.size() - 100));
  CHECK_THROWS_WITH(load_map(dir / "trunc.apmap"), Contains("truncated"));
  test::write_file(dir / "junk.apmap", "hello, this is not a map file at all");
  CHECK_THROWS_WITH(load_map(dir / "junk.apmap"), Contains("bad magic"));
  std::string v2 = bytes;
  v2[8] = 7;
  test::write_file(dir / "v7.apmap", v2);
  CHECK_THROWS_WITH(load_map(dir / "v7.apmap"), Contains("version 7"));
  CHECK_THROWS_WITH(load_map(dir / "missing.apmap"), Contains("cannot open"));
  // The structure check of validation says the same without loading the voxels.
  CHECK_NOTHROW(check_map_file(dir / "m.apmap"));
  CHECK_THROWS_WITH(check_map_file(dir / "trunc.apmap"), Contains("trunc.apmap: truncated map file (block "));
  CHECK_THROWS_WITH(check_map_file(dir / "junk.apmap"), Contains("bad magic"));
  CHECK_THROWS_WITH(check_map_file(dir / "v7.apmap"), Contains("version 7"));
  CHECK_THROWS_WITH(check_map_file(dir / "missing.apmap"), Contains("cannot open"));
  CHECK_THROWS_WITH(check_map_file(dir), Contains("is a folder, not a map file"));
  CHECK_THROWS_WITH(load_map(dir), Contains("is a folder, not a map file"));
  test::write_file(dir / "tail.apmap", bytes + "xyz");
  CHECK_THROWS_WITH(check_map_file(dir / "tail.apmap"), Contains("3 unexpected bytes after the last block"));
  CHECK_THROWS_WITH(load_map(dir / "tail.apmap"), Contains("3 unexpected bytes after the last block"));
  std::string flags = bytes;
  flags[48 + 12] = 5;  // the first block's has_tsdf flag
  test::write_file(dir / "flags.apmap", flags);
  CHECK_THROWS_WITH(check_map_file(dir / "flags.apmap"), Contains("corrupt block record 0"));
}

TEST_CASE("mesh vertices lie on the surface, slice PNG shows distances", "[maps][mesh]") {
  const auto dir = test::temp_dir("maps_mesh");
  const auto map = sphere_map(0.05);
  const TriangleMesh mesh = extract_mesh(*map);
  REQUIRE(mesh.vertices.size() > 1000);
  REQUIRE(mesh.triangles.size() > 1000);
  std::vector<double> err;
  for (const auto& v : mesh.vertices) err.push_back(std::abs(sphere_scene(v.cast<double>())));
  std::sort(err.begin(), err.end());
  INFO("median |sdf| at mesh vertices " << err[err.size() / 2] << ", 95% " << err[err.size() * 95 / 100]);
  CHECK(err[err.size() / 2] < 0.5 * 0.05);
  CHECK(err[err.size() * 95 / 100] < 2 * 0.05);
  write_ply(mesh, dir / "m.ply");
  const std::string ply = test::read_file(dir / "m.ply");
  CHECK_THAT(ply.substr(0, 200), Contains("element vertex " + std::to_string(mesh.vertices.size())));
  CHECK(ply.size() > mesh.vertices.size() * 12 + mesh.triangles.size() * 13);

  SliceOptions o;
  o.height = 1.0;
  o.trajectories.push_back({{0, 0, 1}, {0.5, 0.5, 1}});
  write_slice_png(*map, o, dir / "slice.png");
  const cv::Mat img = cv::imread((dir / "slice.png").string());
  REQUIRE(!img.empty());
  const auto box = map->bounds();
  CHECK(img.cols == static_cast<int>(std::lround(box.sizes().x() / 0.05)) * 4);  // 4 px per voxel
  // Every voxel of the slice has the colour its state says: black occupied, grey unknown.
  const int x0 = static_cast<int>(std::lround(box.min().x() / 0.05));
  const int y1 = static_cast<int>(std::lround(box.max().y() / 0.05)) - 1;
  int black = 0, grey = 0, coloured = 0, wrong = 0;
  for (int r = 0; r < img.rows / 4; ++r)
    for (int c = 0; c < img.cols / 4; ++c) {
      const int x = x0 + c, y = y1 - r, z = 20;
      const cv::Vec3b px = img.at<cv::Vec3b>(r * 4 + 1, c * 4 + 1);  // away from the trajectory line
      const auto d = map->esdf_value(x, y, z);
      const bool occ = map->voxel_state(x, y, z) == VoxelState::Occupied || (d && *d <= 0);
      if (occ) black += px == cv::Vec3b(0, 0, 0), wrong += px != cv::Vec3b(0, 0, 0);
      else if (!d) grey += px == cv::Vec3b(128, 128, 128), wrong += px != cv::Vec3b(128, 128, 128);
      else ++coloured;
    }
  INFO("black " << black << " grey " << grey << " coloured " << coloured << " wrong " << wrong);
  CHECK(black > 20);
  CHECK(grey > 20);
  CHECK(coloured > 200);
  CHECK(wrong < 40);  // only under the trajectory polyline
}
