// Helpers shared by the motion stages (parameters of the camera mount, emitting poses).
#pragma once

#include <Eigen/Core>
#include <memory>

#include "augplan/input_checks.hpp"
#include "augplan/messages.hpp"
#include "augplan/param_set.hpp"
#include "augplan/ports.hpp"
#include "augplan/stage.hpp"
#include "camera_mount.hpp"

namespace augplan::motion {

inline constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

// The outputs every motion stage has (emit_vehicle), so that vehicles stay interchangeable.
inline constexpr Output<VehicleState> kState{"state"};
inline constexpr Output<Pose> kPose{"pose"};
inline constexpr Output<Pose> kCameraPose{"camera_pose"};

/// The camera mount as the user gives it: pitch in degrees, offset in the body frame.
struct CameraMountParams {
  double camera_pitch = 0.0;                                // deg, positive looks down
  Eigen::Vector3d camera_offset = Eigen::Vector3d::Zero();  // m, body frame

  CameraMount mount() const {
    CameraMount m;
    m.pitch = camera_pitch * kDegToRad;
    m.offset = camera_offset;
    return m;
  }
};

/// camera_pitch (deg) and camera_offset ([x, y, z] m, body frame).
inline const ParamSet<CameraMountParams>& camera_mount_params() {
  using P = CameraMountParams;
  static const ParamSet<P> set = ParamSet<P>()
      .bind("camera_pitch", &P::camera_pitch).range(-90, 90).in("deg")
      .describe("camera pitch about body y; positive looks down")
      .bind("camera_offset", &P::camera_offset).range(-kMaxCoordinate, kMaxCoordinate).in("m")
      .describe("camera origin in the body frame (x forward, y left, z up)");
  return set;
}

/// Emits state, pose (T_world_body) and camera_pose (T_world_camera) for one vehicle state.
inline void emit_vehicle(Io& io, const VehicleState& state, const Eigen::Isometry3d& T_body_camera) {
  auto st = io.make<VehicleState>();
  *st = state;
  st->stamp = io.time();
  auto pose = io.make<Pose>();
  pose->T_parent_child = state.T_world_body();
  pose->child_frame_id = "body";
  auto cam = io.make<Pose>();
  cam->T_parent_child = pose->T_parent_child * T_body_camera;
  cam->child_frame_id = "camera";
  kState.emit(io, std::move(st));
  kPose.emit(io, std::move(pose));
  kCameraPose.emit(io, std::move(cam));
}

}  // namespace augplan::motion
