// An analytic test map: a 6 x 4 x 3 m room split at x = 3 by a 0.2 m wall with a 1 m wide,
// 2.2 m high door (y in [1.5, 2.5]). Exact signed distances, optional unknown boxes.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "augplan/map_query.hpp"
#include "augplan/world_model.hpp"

namespace augplan::test {

/// Signed distance to an axis-aligned box: positive outside, negative inside.
inline double box_sdf(const Eigen::AlignedBox3d& b, const Eigen::Vector3d& p) {
  const Eigen::Vector3d q = (p - b.center()).cwiseAbs() - 0.5 * b.sizes();
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

/// Exact geometry of the room (interior [0, 6] x [0, 4] x [0, 3]).
struct BoxRoom {
  static Eigen::AlignedBox3d box(double x0, double y0, double z0, double x1, double y1, double z1) {
    return Eigen::AlignedBox3d(Eigen::Vector3d(x0, y0, z0), Eigen::Vector3d(x1, y1, z1));
  }
  static Eigen::AlignedBox3d interior() { return box(0, 0, 0, 6, 4, 3); }
  /// Signed distance to the nearest surface (shell walls, divider wall and lintel).
  static double sdf(const Eigen::Vector3d& p) {
    const Eigen::AlignedBox3d in = interior();
    double d = -box_sdf(in, p);  // inside the interior: distance to the shell
    d = std::min(d, box_sdf(box(2.9, 0.0, 0.0, 3.1, 1.5, 3.0), p));
    d = std::min(d, box_sdf(box(2.9, 2.5, 0.0, 3.1, 4.0, 3.0), p));
    d = std::min(d, box_sdf(box(2.9, 1.5, 2.2, 3.1, 2.5, 3.0), p));
    return d;
  }
};

/// The room as a MapQuery at 0.1 m: Free/Occupied from the exact distance; Unknown inside any
/// of `unknown` (no distance there, as an ESDF has none for unobserved voxels).
class BoxRoomMap final : public MapQuery {
 public:
  explicit BoxRoomMap(std::vector<Eigen::AlignedBox3d> unknown = {}) : unknown_(std::move(unknown)) {}
  std::string backend() const override { return "box_room"; }
  double resolution() const override { return 0.1; }
  Eigen::AlignedBox3d bounds() const override { return BoxRoom::interior(); }
  VoxelState state(const Eigen::Vector3d& p) const override {
    if (!bounds().contains(p)) return VoxelState::Unknown;
    for (const auto& u : unknown_)
      if (u.contains(p)) return VoxelState::Unknown;
    return BoxRoom::sdf(p) > 0 ? VoxelState::Free : VoxelState::Occupied;
  }
  std::optional<DistanceSample> distance(const Eigen::Vector3d& p) const override {
    if (state(p) == VoxelState::Unknown) return std::nullopt;
    DistanceSample s;
    s.distance = BoxRoom::sdf(p);
    return s;
  }

 private:
  std::vector<Eigen::AlignedBox3d> unknown_;
};

/// A MapQuery over a world's exact signed distance (ground truth, everything known) at
/// `resolution`: the fast way to plan in a simulated world without integrating depth.
class WorldSdfMap final : public MapQuery {
 public:
  WorldSdfMap(const WorldModel& world, double resolution) : world_(world), resolution_(resolution) {}
  std::string backend() const override { return "world_sdf"; }
  double resolution() const override { return resolution_; }
  Eigen::AlignedBox3d bounds() const override { return world_.bounds(); }
  VoxelState state(const Eigen::Vector3d& p) const override {
    if (!bounds().contains(p)) return VoxelState::Unknown;
    return world_.signed_distance(p) > 0 ? VoxelState::Free : VoxelState::Occupied;
  }
  std::optional<DistanceSample> distance(const Eigen::Vector3d& p) const override {
    if (!bounds().contains(p)) return std::nullopt;
    DistanceSample s;
    s.distance = world_.signed_distance(p);
    return s;
  }

 private:
  const WorldModel& world_;
  double resolution_;
};

/// The box room's exact geometry as a WorldModel (no ray casting: the planning tests need only
/// the signed distance).
class BoxRoomWorld final : public WorldModel {
 public:
  std::string name() const override { return "box_room"; }
  Eigen::AlignedBox3d bounds() const override { return BoxRoom::interior(); }
  std::optional<RayHit> raycast(const Eigen::Vector3d&, const Eigen::Vector3d&, double) const override {
    return std::nullopt;
  }
  double signed_distance(const Eigen::Vector3d& p) const override { return BoxRoom::sdf(p); }
};

}  // namespace augplan::test
