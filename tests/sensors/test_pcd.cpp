// io.pcd_writer backend: binary PCD files read back with PCL.
#include <catch2/catch.hpp>

#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <filesystem>

#include "pcd_io.hpp"

using namespace augplan;

TEST_CASE("pcd: binary PCD round trip in sensor and world frame", "[sensors][pcd]") {
  const auto dir = std::filesystem::temp_directory_path() / "augplan_test_pcd";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  PointCloud cloud;
  for (int i = 0; i < 100; ++i) {
    cloud.points.emplace_back(0.1f * i, -0.2f * i, 1.0f + 0.01f * i);
    cloud.intensities.push_back(0.01f * i);
  }
  cloud.T_world_sensor.translation() = Eigen::Vector3d(1, 2, 3);
  cloud.T_world_sensor.linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();

  sensors::write_pcd_binary(cloud, dir / "s.pcd", false);
  sensors::write_pcd_binary(cloud, dir / "w.pcd", true);
  pcl::PointCloud<pcl::PointXYZI> s, w;
  REQUIRE(pcl::io::loadPCDFile(dir / "s.pcd", s) == 0);
  REQUIRE(pcl::io::loadPCDFile(dir / "w.pcd", w) == 0);
  REQUIRE(s.size() == 100);
  REQUIRE(w.size() == 100);
  for (int i = 0; i < 100; ++i) {
    CHECK(s[i].x == cloud.points[i].x());
    CHECK(s[i].z == cloud.points[i].z());
    CHECK(s[i].intensity == cloud.intensities[i]);
    const Eigen::Vector3f pw = (cloud.T_world_sensor.cast<float>() * cloud.points[i]);
    CHECK(w[i].getVector3fMap().isApprox(pw, 1e-5f));
  }
  CHECK(s.sensor_origin_.head<3>().isApprox(Eigen::Vector3f(1, 2, 3)));
  CHECK(s.sensor_orientation_.angularDistance(Eigen::Quaternionf(cloud.T_world_sensor.linear().cast<float>())) < 1e-5f);

  PointCloud empty;
  sensors::write_pcd_binary(empty, dir / "e.pcd", false);
  // PCL's header reader accepts the empty file. (Not loadPCDFile: PCL 1.13's fromPCLPointCloud2
  // takes &data[0] of the empty buffer, undefined behaviour that UBSan reports.)
  pcl::PCLPointCloud2 header;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int version = 0, data_type = 0;
  unsigned int data_idx = 0;
  CHECK(pcl::PCDReader().readHeader((dir / "e.pcd").string(), header, origin, orientation, version, data_type,
                                    data_idx) == 0);
  CHECK(header.width * header.height == 0);
  CHECK_THROWS_WITH(sensors::write_pcd_binary(cloud, dir / "missing_dir" / "x.pcd", false),
                    Catch::Contains("missing_dir"));
  std::filesystem::remove_all(dir);
}
