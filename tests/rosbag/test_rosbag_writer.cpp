// io.rosbag_writer: 7-Scenes frames and their TSDF map recorded to a bag, read back by
// python3-rosbag (topics, types, counts, stamps) and by dataset.rosbag (the same images and
// poses), and mapped again from the bag: the same map, voxel by voxel.
#include <catch2/catch.hpp>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <tuple>

#include "bag_reader.hpp"
#include "rosbag_test_support.hpp"

using namespace augplan;
using namespace augplan::rosbag_test;
using Catch::Matchers::Contains;

namespace {

fs::path seven_scenes() { return shared_data() / "7scenes_redkitchen_50"; }

const char* kMapAndRecord = R"(
  map:
    type: map.tsdf
    inputs: {depth: src.depth, info: src.info, pose: src.pose}
    params: {voxel_size: 0.1, max_ray_length: 4.0}
  rec:
    type: io.rosbag_writer
    inputs: {depth: src.depth, completed: src.depth, rgb: src.rgb, info: src.info, pose: src.pose, map: map.map}
    params: {bag: BAG, path_period: 0.25, esdf_max_distance: 0.5}
)";

std::string record_to(const std::string& bag) {
  std::string s = kMapAndRecord;
  s.replace(s.find("BAG"), 3, bag);
  return s;
}

using Voxel = std::tuple<long, long, long>;
std::vector<Voxel> voxels(const std::vector<Eigen::Vector3f>& pts) {
  std::vector<Voxel> v;
  for (const auto& p : pts)
    v.emplace_back(std::lround(p.x() / 0.1 - 0.5), std::lround(p.y() / 0.1 - 0.5), std::lround(p.z() / 0.1 - 0.5));
  std::sort(v.begin(), v.end());
  return v;
}

}  // namespace

TEST_CASE("io.rosbag_writer: 7-Scenes through a bag gives the folder's frames and the same map", "[rosbag]") {
  if (!fs::exists(seven_scenes())) {
    WARN("skipped: " << seven_scenes() << " is absent");
    return;
  }
  const fs::path dir = temp_dir("writer");
  // 1) folder -> map + bag a.
  const RunResult a = run_yaml(dir / "a", R"(
clock: {dt: 0.1}
stages:
  src:
    type: dataset.7scenes
    params: {folder: ")" + seven_scenes().string() + R"(", stride: 5, max_frames: 6}
)" + record_to("a.bag") + R"(
  sink:
    type: test.collect
    inputs: {depth: src.depth, rgb: src.rgb, pose: src.pose, info: src.info}
    params: {key: seven}
)");
  REQUIRE(a.ok);
  const fs::path bag_a = dir / "a" / "out" / "a.bag";
  REQUIRE(fs::exists(bag_a));
  CHECK_FALSE(fs::exists(bag_a.string() + ".tmp.bag"));

  // 2) python3-rosbag reads it: topics, types, counts, stamps.
  run_python("read_bag.py", bag_a.string() + " " + (dir / "a.json").string());
  const auto j = nlohmann::json::parse(read_text(dir / "a.json"));
  auto topic = [&](const std::string& t) -> const nlohmann::json& {
    INFO("topic " << t);
    REQUIRE(j.contains(t));
    return j.at(t);
  };
  CHECK(topic("/camera/depth/image")["type"] == "sensor_msgs/Image");
  CHECK(topic("/camera/depth/image")["count"] == 6);
  CHECK(topic("/camera/depth/image")["first"]["encoding"] == "32FC1");
  CHECK(topic("/camera/depth/image")["first"]["frame_id"] == "camera");
  CHECK(topic("/augplan/completed_depth")["count"] == 6);
  CHECK(topic("/camera/rgb/image_color")["first"]["encoding"] == "rgb8");
  CHECK(topic("/camera/rgb/image_color")["count"] == 6);
  CHECK(topic("/camera/depth/camera_info")["type"] == "sensor_msgs/CameraInfo");
  CHECK(topic("/camera/depth/camera_info")["first"]["K"][0] == Approx(585.0));
  CHECK(topic("/tf")["type"] == "tf2_msgs/TFMessage");
  CHECK(topic("/tf")["count"] == 6);
  CHECK(topic("/tf")["first"]["children"] == nlohmann::json::array({"camera"}));
  const auto& stamps = topic("/camera/depth/image")["stamps"];
  for (int i = 0; i < 6; ++i) CHECK(stamps[i].get<double>() == Approx(0.1 * i).margin(1e-9));  // tick stamps
  CHECK(topic("/camera/depth/image")["receive_times"][5].get<double>() == Approx(0.5).margin(1e-9));
  CHECK(topic("/augplan/camera_path")["type"] == "nav_msgs/Path");
  CHECK(topic("/augplan/camera_path")["last"]["poses"] == 6);  // the last Path holds the whole trajectory
  CHECK(topic("/augplan/map/occupied")["first"]["fields"] == nlohmann::json::array({"x", "y", "z"}));
  CHECK(topic("/augplan/map/occupied")["first"]["points"].get<int>() > 100);
  CHECK(topic("/augplan/map/esdf")["first"]["fields"] == nlohmann::json::array({"x", "y", "z", "distance"}));

  // 3) dataset.rosbag reads bag a back (32FC1 depth, rgb8, /tf at the image stamps): the same frames.
  const RunResult b = run_yaml(dir / "b", R"(
clock: {dt: 0.1}
stages:
  src:
    type: dataset.rosbag
    params: {bag: ")" + bag_a.string() + R"(", stamps: bag}
)" + record_to("b.bag") + R"(
  sink:
    type: test.collect
    inputs: {depth: src.depth, rgb: src.rgb, pose: src.pose, info: src.info}
    params: {key: through_bag}
)");
  REQUIRE(b.ok);
  const Frames& f = collected()["seven"];
  const Frames& g = collected()["through_bag"];
  REQUIRE(f.depth.size() == 6);
  REQUIRE(g.depth.size() == 6);
  REQUIRE(g.pose.size() == 6);
  for (int i = 0; i < 6; ++i) {
    INFO("frame " << i);
    CHECK(g.depth[i]->depth == f.depth[i]->depth);
    CHECK(g.rgb[i]->image == f.rgb[i]->image);
    CHECK(g.info[i]->fx == f.info[i]->fx);
    CHECK((g.pose[i]->T_parent_child.matrix() - f.pose[i]->T_parent_child.matrix()).cwiseAbs().maxCoeff() < 1e-12);
  }

  // 4) The map built from the bag equals the folder's, voxel by voxel.
  rosbag::BagReader ra(bag_a.string()), rb((dir / "b" / "out" / "b.bag").string());
  const auto occ_a = ra.read_cloud("/augplan/map/occupied", 0), occ_b = rb.read_cloud("/augplan/map/occupied", 0);
  CHECK(j["/augplan/map/occupied"]["first"]["points"] == occ_a.points.size());  // both readers agree
  CHECK(voxels(occ_a.points) == voxels(occ_b.points));
  const auto esdf_a = ra.read_cloud("/augplan/map/esdf", 0, "distance"), esdf_b = rb.read_cloud("/augplan/map/esdf", 0, "distance");
  REQUIRE(esdf_a.points.size() == esdf_b.points.size());
  CHECK(voxels(esdf_a.points) == voxels(esdf_b.points));
  double max_diff = 0;
  for (std::size_t i = 0; i < esdf_a.values.size(); ++i)
    max_diff = std::max(max_diff, static_cast<double>(std::abs(esdf_a.values[i] - esdf_b.values[i])));
  CHECK(max_diff < 1e-5);
  std::printf("7-Scenes map through a bag: %zu occupied voxels, %zu ESDF voxels, max ESDF difference %.3g m\n",
              occ_a.points.size(), esdf_a.points.size(), max_diff);
}
