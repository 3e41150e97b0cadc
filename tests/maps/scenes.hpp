// Analytic test scenes for the maps tests: exact SDFs and z-depth images by sphere tracing.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <vector>

#include "augplan/maps/tsdf_esdf_mapper.hpp"

namespace maps_test {

using Sdf = std::function<double(const Eigen::Vector3d&)>;

inline double box_sdf(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const Eigen::Vector3d& p) {
  const Eigen::Vector3d c = (lo + hi) / 2, h = (hi - lo) / 2;
  const Eigen::Vector3d q = (p - c).cwiseAbs() - h;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}
/// Inside of the room [-2, 2]^2 x [0, 2.5] is free (positive).
inline double room_sdf(const Eigen::Vector3d& p) { return -box_sdf({-2, -2, 0}, {2, 2, 2.5}, p); }
inline double sphere_scene(const Eigen::Vector3d& p) {
  return std::min(room_sdf(p), (p - Eigen::Vector3d(0.9, 0.2, 1.0)).norm() - 0.5);
}
inline double cylinder_scene(const Eigen::Vector3d& p) {
  return std::min(room_sdf(p), Eigen::Vector2d(p.x() + 0.9, p.y() - 0.5).norm() - 0.35);
}

struct Camera {
  int width = 160, height = 120;
  double f = 110, cx = 79.5, cy = 59.5;
};

/// Camera at `pos`, looking along yaw (about z) and pitched down by `pitch` (rad).
inline Eigen::Isometry3d look(const Eigen::Vector3d& pos, double yaw, double pitch = 0.2) {
  const Eigen::Vector3d fwd(std::cos(yaw) * std::cos(pitch), std::sin(yaw) * std::cos(pitch), -std::sin(pitch));
  const Eigen::Vector3d right = fwd.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d down = fwd.cross(right);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = right;
  T.linear().col(1) = down;
  T.linear().col(2) = fwd;
  T.translation() = pos;
  return T;
}

/// z-depth image by sphere tracing the exact SDF (0 where nothing is hit within 20 m).
inline std::vector<float> render(const Sdf& sdf, const Camera& cam, const Eigen::Isometry3d& T) {
  std::vector<float> depth(static_cast<std::size_t>(cam.width) * cam.height, 0.0f);
  for (int v = 0; v < cam.height; ++v)
    for (int u = 0; u < cam.width; ++u) {
      const Eigen::Vector3d ray_c((u - cam.cx) / cam.f, (v - cam.cy) / cam.f, 1.0);
      const Eigen::Vector3d dir = T.linear() * ray_c.normalized();
      double t = 0;
      for (int k = 0; k < 200 && t < 20; ++k) {
        const double d = sdf(T.translation() + dir * t);
        if (d < 1e-5) {
          depth[v * cam.width + u] = static_cast<float>(t / ray_c.norm());
          break;
        }
        t += d;
      }
    }
  return depth;
}

inline augplan::maps::DepthFrame frame(const std::vector<float>& depth, const Camera& cam, const Eigen::Isometry3d& T) {
  augplan::maps::DepthFrame f;
  f.depth = depth.data();
  f.width = cam.width;
  f.height = cam.height;
  f.fx = f.fy = cam.f;
  f.cx = cam.cx;
  f.cy = cam.cy;
  f.T_world_camera = T;
  return f;
}

/// The mapper at voxel size `vs` with a truncation of 3 voxels and no occupied sphere (its
/// invented obstacles would distort comparisons with the exact SDF).
inline augplan::maps::MapperConfig config(double vs) {
  augplan::maps::MapperConfig c;
  c.voxel_size = vs;
  c.truncation = 3 * vs;
  c.occupied_sphere_radius = 0;
  return c;
}

/// Poses of a small loop around the room centre, looking outwards.
inline std::vector<Eigen::Isometry3d> loop_poses(int n) {
  std::vector<Eigen::Isometry3d> out;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * M_PI * k / n;
    out.push_back(look(Eigen::Vector3d(0.3 * std::cos(a), 0.3 * std::sin(a), 1.2 + 0.1 * std::sin(2 * a)), a + 0.3));
  }
  return out;
}

/// Centre of global voxel (x, y, z).
inline Eigen::Vector3d centre(int x, int y, int z, double vs) {
  return (Eigen::Vector3d(x, y, z) + Eigen::Vector3d::Constant(0.5)) * vs;
}

}  // namespace maps_test
