// dataset.rosbag on a bag written by python3-rosbag from the TUM frames of ../shared/data, against
// dataset.tum on the same folder: the same images, intrinsics and interpolated poses; the frame
// in the deliberate gap of /tf skipped and counted.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "rosbag_test_support.hpp"

using namespace augplan;
using namespace augplan::rosbag_test;

namespace {

const std::string kCollect = R"(
  sink:
    type: test.collect
    inputs: {depth: src.depth, rgb: src.rgb, pose: src.pose, info: src.info}
    params: {key: KEY}
)";

std::string collect(const std::string& key) {
  std::string s = kCollect;
  s.replace(s.find("KEY"), 3, key);
  return s;
}

/// A pipeline head: the clock and a dataset.rosbag stage `src` on the sample bag's depth topic,
/// with `params` (YAML flow entries) after the common ones.
std::string bag_source(const std::string& dt, const std::string& params) {
  return "clock: {dt: " + dt + "}\nstages:\n  src:\n    type: dataset.rosbag\n    params: {bag: \"" +
         sample_bag().string() + "\", depth_topic: /camera/depth/image_raw, depth_unit: 0.0002,\n             " +
         params + "}\n";
}

// dataset.tum: the first 6 frames of the folder, ground truth interpolated like the bag reader.
const Frames& folder_frames() {
  static bool done = false;
  if (!done) {
    const RunResult r = run_yaml(temp_dir("tum_folder"), R"(
clock: {dt: 0.1}
stages:
  src:
    type: dataset.tum
    params: {folder: ")" + tum_folder().string() + R"(", camera: fr1, max_frames: 6, stamps: dataset,
             max_pose_difference: 0.02}
)" + collect("folder"));
    REQUIRE(r.ok);
    done = true;
  }
  return collected()["folder"];
}

double metric(const RunResult& r, const std::string& stage, const std::string& key) {
  for (const auto& rec : r.records)
    if (rec.stage == stage)
      if (auto v = rec.metrics->value(key)) return *v;
  return -1;
}

}  // namespace

TEST_CASE("dataset.rosbag: python3-rosbag sample bag gives dataset.tum's images, intrinsics and poses", "[rosbag]") {
  AUGPLAN_REQUIRE_TUM_DATA();
  const Frames& folder = folder_frames();
  REQUIRE(folder.depth.size() == 6);
  REQUIRE(folder.pose.size() == 6);

  const RunResult r = run_yaml(temp_dir("bag_tf"),
      bag_source("0.1", R"(pose_tolerance: 0.02, stamps: bag)") + collect("bag_tf"));
  REQUIRE(r.ok);
  CHECK(r.ticks == 5);  // 6 frames, frame 3 has no /tf within 0.02 s: one frame per tick
  CHECK(metric(r, "src", "frames_emitted") == 5);
  CHECK(metric(r, "src", "skipped_without_pose") == 1);
  const Frames& bag = collected()["bag_tf"];
  REQUIRE(bag.depth.size() == 5);
  REQUIRE(bag.rgb.size() == 5);
  REQUIRE(bag.pose.size() == 5);
  REQUIRE(bag.info.size() == 5);
  const std::vector<int> folder_index{0, 1, 2, 4, 5};
  for (std::size_t k = 0; k < 5; ++k) {
    const std::size_t i = folder_index[k];
    INFO("bag frame " << k << ", folder frame " << i);
    CHECK(bag.depth[k]->stamp == Approx(folder.depth[i]->stamp).margin(1e-6));
    CHECK(bag.depth[k]->depth == folder.depth[i]->depth);  // 16UC1 * 0.0002 = PNG / 5000, bit for bit
    CHECK(bag.rgb[k]->image == folder.rgb[i]->image);      // rgb8 -> B, G, R as OpenCV's imread
    CHECK(bag.info[k]->fx == folder.info[i]->fx);
    CHECK(bag.info[k]->cy == folder.info[i]->cy);
    CHECK(bag.info[k]->width == 640);
    // /tf world -> kinect (interpolated) * /tf_static kinect -> optical = groundtruth.txt interpolated.
    const Eigen::Isometry3d& a = bag.pose[k]->T_parent_child;
    const Eigen::Isometry3d& b = folder.pose[i]->T_parent_child;
    CHECK((a.translation() - b.translation()).norm() < 1e-6);
    CHECK(Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle() < 1e-6);
  }
  // Poses really are interpolated: frame 0 lies between ground-truth samples, not on one.
  CHECK(bag.pose[0]->T_parent_child.translation().x() != Approx(1.3357).margin(1e-6));
  // Both headers name openni_rgb_optical_frame: registered, so the colour shares the depth's frame.
  CHECK(bag.rgb[0]->frame_id == "camera");
  CHECK(bag.depth[0]->frame_id == "camera");
}

TEST_CASE("dataset.rosbag: colour_registered overrides the header rule for complete.network's colour: auto",
          "[rosbag]") {
  AUGPLAN_REQUIRE_TUM_DATA();
  const RunResult r = run_yaml(temp_dir("bag_unregistered"),
      bag_source("0.1", R"(poses: none, colour_registered: false, max_frames: 2)") + collect("bag_unregistered"));
  REQUIRE(r.ok);
  const Frames& bag = collected()["bag_unregistered"];
  REQUIRE(bag.rgb.size() == 2);
  CHECK(bag.rgb[0]->frame_id == "colour_camera");
  CHECK(bag.depth[0]->frame_id == "camera");
}

TEST_CASE("dataset.rosbag: poses from a PoseStamped or Odometry topic, no gap there", "[rosbag]") {
  AUGPLAN_REQUIRE_TUM_DATA();
  const Frames& folder = folder_frames();
  for (const std::string topic : {"/camera/pose", "/odom"}) {
    const std::string key = "bag_topic" + topic;
    const RunResult r = run_yaml(temp_dir("bag_topic"),
        bag_source("0.1", R"(poses: topic, pose_topic: )" + topic + R"(, pose_tolerance: 0.02, colour_topic: "")") +
            collect(key));
    REQUIRE(r.ok);
    const Frames& bag = collected()[key];
    REQUIRE(bag.pose.size() == 6);
    CHECK(bag.rgb.empty());
    for (std::size_t i = 0; i < 6; ++i) {
      INFO(topic << " frame " << i);
      CHECK((bag.pose[i]->T_parent_child.translation() - folder.pose[i]->T_parent_child.translation()).norm() < 1e-6);
      CHECK(bag.pose[i]->stamp == Approx(0.1 * i));  // stamps: tick (the default)
    }
  }
}

TEST_CASE("dataset.rosbag: time window, stride and bag-time playback", "[rosbag]") {
  AUGPLAN_REQUIRE_TUM_DATA();
  // Frames are ~0.1 s apart; at dt 0.25 bag_time plays the newest due frame and drops the rest.
  const RunResult r = run_yaml(temp_dir("bag_clock"),
      bag_source("0.25", R"(poses: none, playback: bag_time, stamps: bag)") + collect("bag_clock"));
  REQUIRE(r.ok);
  const Frames& f = collected()["bag_clock"];
  // Frames at ~0, 0.1, 0.2, 0.3, 0.4, 0.5 s: ticks 0 (0), 1 (0.25: 0.2), 2 (0.5: 0.4 or 0.5).
  REQUIRE(f.depth.size() >= 3);
  CHECK(f.pose.empty());
  CHECK(f.depth[0]->stamp == Approx(folder_frames().depth[0]->stamp).margin(1e-6));
  CHECK(f.depth[1]->stamp == Approx(folder_frames().depth[2]->stamp).margin(1e-6));
  CHECK(metric(r, "src", "dropped_by_clock") + metric(r, "src", "frames_emitted") == 6);

  const RunResult w = run_yaml(temp_dir("bag_window"),
      bag_source("0.1", R"(poses: none, start_time: 0.15, stride: 2, stamps: bag)") + collect("bag_window"));
  REQUIRE(w.ok);
  const Frames& g = collected()["bag_window"];
  REQUIRE(g.depth.size() == 2);  // frames 2..5, every 2nd: 2 and 4
  CHECK(g.depth[0]->stamp == Approx(folder_frames().depth[2]->stamp).margin(1e-6));
  CHECK(g.depth[1]->stamp == Approx(folder_frames().depth[4]->stamp).margin(1e-6));
  CHECK(metric(w, "src", "skipped_outside_window") == 2);
}

TEST_CASE("dataset.rosbag: PointCloud2 xyz with the sensor pose of its stamp", "[rosbag]") {
  AUGPLAN_REQUIRE_TUM_DATA();
  // Clouds exist for frames 0 and 1: every 16th pixel of every 16th row with depth.
  const RunResult r = run_yaml(temp_dir("bag_cloud"),
      bag_source("0.1", R"(pose_tolerance: 0.02, cloud_topic: /camera/depth/points, cloud_tolerance: 0.01)") +
          R"(  sink:
    type: test.collect
    inputs: {depth: src.depth, pose: src.pose, cloud: src.cloud}
    params: {key: cloud}
)");
  REQUIRE(r.ok);
  CHECK(metric(r, "src", "clouds_emitted") == 2);
  const Frames& f = collected()["cloud"];
  REQUIRE(f.cloud.size() == 2);
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& depth = f.depth[k]->depth;
    std::size_t valid = 0;
    for (int v = 0; v < depth.height(); v += 16)
      for (int u = 0; u < depth.width(); u += 16) valid += depth.at(u, v) > 0;
    CHECK(f.cloud[k]->points.size() == valid);
    // The cloud shares the depth image's frame and stamp: the same pose.
    CHECK((f.cloud[k]->T_world_sensor.matrix() - f.pose[k]->T_parent_child.matrix()).cwiseAbs().maxCoeff() < 1e-9);
    CHECK(f.cloud[k]->frame_id == "openni_rgb_optical_frame");
    // The first point is the first grid pixel with depth, back-projected with the fr1 intrinsics.
    int u0 = -1, v0 = -1;
    for (int v = 0; v < depth.height() && u0 < 0; v += 16)
      for (int u = 0; u < depth.width(); u += 16)
        if (depth.at(u, v) > 0) {
          u0 = u, v0 = v;
          break;
        }
    REQUIRE(u0 >= 0);
    const Eigen::Vector3f& p0 = f.cloud[k]->points.front();
    const double z = depth.at(u0, v0);
    CHECK(p0.z() == Approx(z).margin(1e-6));
    CHECK(p0.x() == Approx((u0 - 318.6) / 517.3 * z).margin(1e-5));
    CHECK(p0.y() == Approx((v0 - 255.3) / 516.5 * z).margin(1e-5));
  }
}
