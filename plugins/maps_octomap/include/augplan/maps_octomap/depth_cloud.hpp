// augplan maps_octomap — depth image back-projection into world points.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "augplan/image.hpp"
#include "augplan/messages.hpp"

namespace augplan::maps_octomap {

/// World-frame points (m) of every valid pixel of a z-depth image (0, NaN, inf and negative
/// values are invalid), p_world = T_world_camera * back_project(u, v, z). `stride` > 1 keeps
/// every stride-th row and column. Throws std::invalid_argument when the image size does not
/// match `info`.
std::vector<Eigen::Vector3f> depth_to_world_points(const Image<float>& depth, const CameraInfo& info,
                                                   const Eigen::Isometry3d& T_world_camera,
                                                   int stride = 1);

/// The hit weight in [0, 1] of each point depth_to_world_points returns (same pixels, same
/// order), from the image's per-pixel confidence, as map.tsdf weighs its surface updates: for
/// "laplace_scale" b (m), 1 / (1 + (b / b0)^2); for "weight", the value clamped to [0, 1];
/// non-finite or negative values weigh 0. Throws std::invalid_argument for another kind or a
/// confidence image of another size.
std::vector<float> depth_hit_weights(const Image<float>& depth, const Image<float>& confidence,
                                     const std::string& confidence_kind, double b0, int stride = 1);

}  // namespace augplan::maps_octomap
