// Helpers shared by the motion stages (parameters of the camera mount, emitting poses).
#pragma once

#include <memory>
#include <vector>

#include "augplan/input_checks.hpp"
#include "augplan/messages.hpp"
#include "augplan/stage.hpp"
#include "camera_mount.hpp"

namespace augplan::motion {

inline constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

/// Adds camera_pitch (deg) and camera_offset ([x, y, z] m, body frame).
inline StageSpec& add_camera_mount_params(StageSpec& s) {
  return s
      .param(ParamSpec::real("camera_pitch", 0.0).range(-90, 90).in("deg").describe(
          "camera pitch about body y; positive looks down"))
      .param(ParamSpec::reals("camera_offset", {0, 0, 0}).with_length(3).range(-kMaxCoordinate, kMaxCoordinate)
                 .in("m").describe("camera origin in the body frame (x forward, y left, z up)"));
}

inline CameraMount camera_mount_from(const Params& p) {
  CameraMount m;
  m.pitch = p.real("camera_pitch") * kDegToRad;
  const auto& o = p.get<std::vector<double>>("camera_offset");
  m.offset = Eigen::Vector3d(o[0], o[1], o[2]);
  return m;
}

/// Emits state, pose (T_world_body) and camera_pose (T_world_camera) for one vehicle state.
inline void emit_vehicle(Io& io, const VehicleState& state, const Eigen::Isometry3d& T_body_camera) {
  auto st = io.make<VehicleState>();
  *st = state;
  st->stamp = io.time();
  auto pose = io.make<Pose>();
  pose->T_world_body = state.T_world_body();
  pose->child_frame_id = "body";
  auto cam = io.make<Pose>();
  cam->T_world_body = pose->T_world_body * T_body_camera;
  cam->child_frame_id = "camera";
  io.emit("state", std::shared_ptr<const VehicleState>(std::move(st)));
  io.emit("pose", std::shared_ptr<const Pose>(std::move(pose)));
  io.emit("camera_pose", std::shared_ptr<const Pose>(std::move(cam)));
}

}  // namespace augplan::motion
