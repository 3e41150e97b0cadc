// The box_room scene of ../shared/data/box_room_320x240 as exact geometry: an 8 x 6 x 3 m
// room (solid outside) with three solid boxes, rendered by ray casting.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "augplan/messages.hpp"
#include "augplan/world_model.hpp"

namespace box_room {

using Box = Eigen::AlignedBox3d;

inline const Box kRoom(Eigen::Vector3d(-4, -3, 0), Eigen::Vector3d(4, 3, 3));
inline const std::array<Box, 3> kBoxes{Box(Eigen::Vector3d(1.5, -0.5, 0), Eigen::Vector3d(2.5, 0.5, 1.2)),
                                       Box(Eigen::Vector3d(-2.5, 1.0, 0), Eigen::Vector3d(-1.8, 2.2, 2.0)),
                                       Box(Eigen::Vector3d(-0.6, -2.4, 0.8), Eigen::Vector3d(0.4, -1.9, 1.6))};

/// Euclidean distance from p to a box (0 inside).
inline double box_distance(const Eigen::Vector3d& p, const Box& b) {
  return (b.min() - p).cwiseMax(p - b.max()).cwiseMax(0.0).norm();
}

inline bool inside_open(const Eigen::Vector3d& p, const Box& b) {
  return (p.array() > b.min().array()).all() && (p.array() < b.max().array()).all();
}

/// Exact signed distance (positive in free space): the free space is the room minus the boxes;
/// inside solids the distance to free space is taken over a decomposition of the free space
/// into axis-aligned cells (exact for this scene).
class World final : public augplan::WorldModel {
 public:
  World() {
    std::vector<double> xs{-4, 4}, ys{-3, 3}, zs{0, 3};
    for (const auto& b : kBoxes) {
      xs.push_back(b.min().x()), xs.push_back(b.max().x());
      ys.push_back(b.min().y()), ys.push_back(b.max().y());
      zs.push_back(b.min().z()), zs.push_back(b.max().z());
    }
    for (auto* v : {&xs, &ys, &zs}) {
      std::sort(v->begin(), v->end());
      v->erase(std::unique(v->begin(), v->end()), v->end());
    }
    for (std::size_t i = 0; i + 1 < xs.size(); ++i)
      for (std::size_t j = 0; j + 1 < ys.size(); ++j)
        for (std::size_t k = 0; k + 1 < zs.size(); ++k) {
          const Box c(Eigen::Vector3d(xs[i], ys[j], zs[k]), Eigen::Vector3d(xs[i + 1], ys[j + 1], zs[k + 1]));
          bool solid = false;
          for (const auto& b : kBoxes) solid = solid || inside_open(c.center(), b);
          if (!solid) free_cells_.push_back(c);
        }
  }
  std::string name() const override { return "box_room"; }
  Eigen::AlignedBox3d bounds() const override {
    return Box(Eigen::Vector3d(-4.2, -3.2, -0.2), Eigen::Vector3d(4.2, 3.2, 3.2));
  }
  bool is_solid(const Eigen::Vector3d& p) const {
    if (!inside_open(p, kRoom)) return true;
    for (const auto& b : kBoxes)
      if (inside_open(p, b)) return true;
    return false;
  }
  double signed_distance(const Eigen::Vector3d& p) const override {
    if (!is_solid(p)) {
      const Eigen::Vector3d a = p - kRoom.min(), b = kRoom.max() - p;
      double d = std::min(a.minCoeff(), b.minCoeff());
      for (const auto& bx : kBoxes) d = std::min(d, box_distance(p, bx));
      return d;
    }
    double d = std::numeric_limits<double>::infinity();
    for (const auto& c : free_cells_) d = std::min(d, box_distance(p, c));
    return -d;
  }
  std::optional<augplan::RayHit> raycast(const Eigen::Vector3d& o, const Eigen::Vector3d& dir,
                                         double max_range) const override {
    const double n = dir.norm();
    const Eigen::Vector3d d = dir / n;
    double t = std::numeric_limits<double>::infinity();
    // Leaving the room (camera inside it).
    for (int a = 0; a < 3; ++a) {
      if (d[a] > 1e-12) t = std::min(t, (kRoom.max()[a] - o[a]) / d[a]);
      if (d[a] < -1e-12) t = std::min(t, (kRoom.min()[a] - o[a]) / d[a]);
    }
    for (const auto& b : kBoxes) {
      double t0 = 0, t1 = std::numeric_limits<double>::infinity();
      for (int a = 0; a < 3; ++a) {
        if (std::abs(d[a]) < 1e-12) {
          if (o[a] < b.min()[a] || o[a] > b.max()[a]) t0 = t1 + 1;
          continue;
        }
        double ta = (b.min()[a] - o[a]) / d[a], tb = (b.max()[a] - o[a]) / d[a];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
      }
      if (t0 <= t1 && t0 > 0) t = std::min(t, t0);
    }
    if (!(t <= max_range * n)) return std::nullopt;
    augplan::RayHit h;
    h.distance = t;
    h.point = o + t * d;
    h.material = augplan::Material::Textured;
    return h;
  }

 private:
  std::vector<Box> free_cells_;
};

inline augplan::CameraInfo camera_info(int width = 320, int height = 240) {
  augplan::CameraInfo c;
  c.width = width;
  c.height = height;
  c.fx = c.fy = 262.5 * width / 320.0;
  c.cx = (width - 1) / 2.0;
  c.cy = (height - 1) / 2.0;
  return c;
}

/// Camera k of n on the dataset's path: 1.2 m circle, height 1.4 +- 0.3 m, looking outward and
/// 20 degrees ahead, pitched 10 degrees down. T_world_camera, optical frame.
inline Eigen::Isometry3d camera_pose(int k, int n) {
  const double th = 2 * M_PI * k / n, yaw = th + 20.0 * M_PI / 180, pitch = -10.0 * M_PI / 180;
  const Eigen::Vector3d z(std::cos(yaw) * std::cos(pitch), std::sin(yaw) * std::cos(pitch), std::sin(pitch));
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.translation() = Eigen::Vector3d(1.2 * std::cos(th), 1.2 * std::sin(th), 1.4 + 0.3 * std::sin(2 * th));
  return T;
}

/// Z-depth image seen from T_world_camera (0 where nothing is hit within max_range).
inline augplan::Image<float> render_depth(const World& w, const augplan::CameraInfo& c, const Eigen::Isometry3d& T,
                                          double max_range = 100.0) {
  augplan::Image<float> img(c.width, c.height, 1, 0.0f);
  for (int v = 0; v < c.height; ++v)
    for (int u = 0; u < c.width; ++u) {
      const Eigen::Vector3d d_c((u - c.cx) / c.fx, (v - c.cy) / c.fy, 1.0);
      const Eigen::Vector3d d_w = T.linear() * d_c;
      if (auto h = w.raycast(T.translation(), d_w, max_range * d_w.norm()))
        img.at(u, v) = static_cast<float>(h->distance / d_w.norm());  // t along d_c: z-depth
    }
  return img;
}

/// The analytic room, built once per process.
inline const World& world() {
  static const World w;
  return w;
}

/// Depth frames of the n-camera test path (camera_pose(k, n), 320 x 240), rendered once per
/// process and n.
inline const std::vector<augplan::Image<float>>& path_frames(int n) {
  static std::map<int, std::vector<augplan::Image<float>>> cache;
  auto& f = cache[n];
  if (f.empty()) {
    const augplan::CameraInfo c = camera_info();
    for (int k = 0; k < n; ++k) f.push_back(render_depth(world(), c, camera_pose(k, n)));
  }
  return f;
}

/// Dataset helpers (../shared/data/box_room_320x240); empty when absent.
inline std::string dataset_dir() { return std::string(AUGPLAN_SHARED_DATA) + "/box_room_320x240"; }

inline std::vector<Eigen::Isometry3d> dataset_poses() {
  std::vector<Eigen::Isometry3d> out;
  std::ifstream in(dataset_dir() + "/poses_T_G_C.txt");
  double m[12];
  while (in) {
    for (double& x : m) in >> x;
    if (!in) break;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) T.linear()(r, c) = m[4 * r + c];
      T.translation()[r] = m[4 * r + 3];
    }
    out.push_back(T);
  }
  return out;
}

inline augplan::Image<float> dataset_depth(int k) {
  char name[64];
  std::snprintf(name, sizeof name, "/depth_%04d.f32", k);
  augplan::Image<float> img(320, 240);
  std::ifstream in(dataset_dir() + name, std::ios::binary);
  in.read(reinterpret_cast<char*>(img.data()), static_cast<std::streamsize>(img.size() * sizeof(float)));
  if (!in) return {};
  return img;
}

}  // namespace box_room
