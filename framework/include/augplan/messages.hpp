// augplan — the message types exchanged between stages.
//
// Conventions (all messages):
//  * SI units; depth and distances in metres (float for images), time in seconds.
//  * World frame: z up, right-handed. Camera optical frame: x right, y down, z forward.
//  * Transforms are named T_<to>_<from>: p_world = T_world_camera * p_camera; Pose names its
//    frames in frame_id / child_frame_id and its transform T_parent_child.
//  * Invalid depth is 0.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "augplan/image.hpp"
#include "augplan/map_query.hpp"
#include "augplan/message.hpp"
#include "augplan/world_model.hpp"

namespace augplan {

/// 8-bit colour image, 3 channels in OpenCV's B, G, R order.
struct RgbImage : Message {
  AUGPLAN_MESSAGE(RgbImage)
  Image<std::uint8_t> image;  // channels() == 3
  std::string frame_id = "camera";
};

/// Z-depth image in metres (distance along the optical axis, not along the ray); 0 = invalid.
/// Optional per-pixel confidence of the same size. Its meaning is given by `confidence_kind`:
///  * "laplace_scale": the scale b (metres) of a Laplace error model; smaller = more certain.
///  * "weight": a weight in [0, 1]; larger = more certain.
struct DepthImage : Message {
  AUGPLAN_MESSAGE(DepthImage)
  Image<float> depth;
  std::optional<Image<float>> confidence;
  std::string confidence_kind;
  std::string frame_id = "camera";
};

/// Per-pixel labels (e.g. material class of the surface seen by each pixel).
struct LabelImage : Message {
  AUGPLAN_MESSAGE(LabelImage)
  Image<std::uint16_t> labels;
  /// What the label values mean, e.g. "material" (values of augplan::Material).
  std::string meaning;
  std::string frame_id = "camera";
};

/// Pinhole intrinsics, no distortion. Pixel centres are at integer coordinates:
/// u = fx * x / z + cx, v = fy * y / z + cy (camera optical frame).
struct CameraInfo : Message {
  AUGPLAN_MESSAGE(CameraInfo)
  int width = 0;
  int height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;
  std::string frame_id = "camera";

  Eigen::Vector2d project(const Eigen::Vector3d& p_camera) const {
    return {fx * p_camera.x() / p_camera.z() + cx, fy * p_camera.y() / p_camera.z() + cy};
  }
  /// Point at z-depth `z` through pixel (u, v), in the camera frame.
  Eigen::Vector3d back_project(double u, double v, double z) const {
    return {(u - cx) / fx * z, (v - cy) / fy * z, z};
  }
};

/// Rigid pose of frame `child_frame_id` in frame `frame_id` (normally "world"):
/// p_parent = T_parent_child * p_child. The same message carries body poses (child "body") and
/// camera poses (child "camera", the optical frame), so the field is named by the roles of the
/// two frames, not by one of them.
struct Pose : Message {
  AUGPLAN_MESSAGE(Pose)
  Eigen::Isometry3d T_parent_child = Eigen::Isometry3d::Identity();
  std::string frame_id = "world";        // the parent frame
  std::string child_frame_id = "body";   // the frame whose pose this is
};

/// Kinematic state of a vehicle in the world frame.
struct VehicleState : Message {
  AUGPLAN_MESSAGE(VehicleState)
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      // m
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      // m/s
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  // m/s^2
  double yaw = 0.0;                                        // rad, about world z
  Eigen::Isometry3d T_world_body() const {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T.translation() = position;
    return T;
  }
};

/// Points in the sensor frame, plus the sensor pose at capture time (so maps can cast rays
/// from the sensor origin). `colors` (B, G, R) and `intensities` are empty or one per point.
struct PointCloud : Message {
  AUGPLAN_MESSAGE(PointCloud)
  std::vector<Eigen::Vector3f> points;  // m, sensor frame
  std::vector<std::array<std::uint8_t, 3>> colors;
  std::vector<float> intensities;
  Eigen::Isometry3d T_world_sensor = Eigen::Isometry3d::Identity();
  std::string frame_id = "sensor";
};

/// One polynomial piece of a trajectory: p(t) = sum_k coefficients.col(k) * t^k,
/// t in [0, duration] local time (s). coefficients is 3 x (degree + 1), world frame, metres.
struct PolynomialSegment {
  double duration = 0.0;
  Eigen::MatrixXd coefficients;
};

/// Outcome of a planning request. Expected failures are outcomes, never exceptions.
enum class PlanStatus : std::uint8_t {
  Success = 0,
  NoPath = 1,        // the planner searched and found nothing
  StartInvalid = 2,  // start in collision, unknown or outside the map
  GoalInvalid = 3,   // goal in collision, unknown or outside the map
  Timeout = 4,       // time budget spent before any solution
  InCollision = 5,   // a trajectory was produced but fails the collision check
  Failed = 6,        // anything else (e.g. solver failure); see `detail`
  // Appended so that the values above (recordings, tables) keep their meaning.
  Unknown = 7,       // not set by the producer: the default of Path and Trajectory
};

const char* to_string(PlanStatus s);

/// A geometric path (piecewise-linear, world frame, metres) from a global planner such as RRT*.
/// waypoints.front() is the start, waypoints.back() the goal; empty unless status == Success.
/// The producer sets `status` (Success too): a consumer treats the default Unknown as a failure.
struct Path : Message {
  AUGPLAN_MESSAGE(Path)
  std::vector<Eigen::Vector3d> waypoints;
  PlanStatus status = PlanStatus::Unknown;
  std::string detail;  // human-readable reason for a failure
  int goal_id = 0;     // Goal::id of the request this answers
  double length() const;
};

/// Piecewise-polynomial position trajectory in the world frame, starting at absolute
/// simulated time `t_start`. Evaluation clamps to [0, duration()].
/// Planners set `status` (Success too) and `detail`; a trajectory that is not Success (the
/// default Unknown included) must not be flown as if it were safe (it may be empty, or present
/// for inspection).
struct Trajectory : Message {
  AUGPLAN_MESSAGE(Trajectory)
  double t_start = 0.0;
  std::vector<PolynomialSegment> segments;
  PlanStatus status = PlanStatus::Unknown;
  std::string detail;
  int goal_id = 0;

  double duration() const;
  bool empty() const { return segments.empty(); }
  /// Derivative `order` (0 position, 1 velocity, ...) at time t (s) since t_start.
  Eigen::Vector3d evaluate(double t, int order = 0) const;
};

/// A navigation goal in the world frame.
struct Goal : Message {
  AUGPLAN_MESSAGE(Goal)
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  std::optional<double> yaw;  // rad
  double tolerance = 1.0;     // m; reached when within this distance
  int id = 0;                 // index of the goal within its mission
};

/// A metrics record: named scalars and string labels, in insertion order.
/// Every Metrics packet emitted on an output port is also collected into the run's metrics file.
/// Values named "ms" or "<something>_ms" are wall-clock durations: they are written to the
/// timing file instead, so that the metrics file is byte-identical for the same config and seed.
struct Metrics : Message {
  AUGPLAN_MESSAGE(Metrics)
  std::vector<std::pair<std::string, double>> values;
  std::vector<std::pair<std::string, std::string>> labels;

  Metrics& set(std::string key, double value);
  Metrics& label(std::string key, std::string value);
  std::optional<double> value(std::string_view key) const;
};

/// Shared read access to a map backend. The referenced map is an immutable snapshot:
/// thread-safe to query concurrently while the mapper builds the next one.
struct MapHandle : Message {
  AUGPLAN_MESSAGE(MapHandle)
  std::shared_ptr<const MapQuery> map;
};

/// Shared read access to a simulated world's exact geometry (ground truth). Immutable.
struct WorldHandle : Message {
  AUGPLAN_MESSAGE(WorldHandle)
  std::shared_ptr<const WorldModel> world;
};

}  // namespace augplan
