// An analytic MapQuery for the explorer tests: one axis-aligned box of known free space with
// occupied boxes (walls) inside or around it; everything else is unknown. Distances treat unknown
// space as an obstacle (as map.tsdf's hallucinated obstacles do), so a free point's distance is
// the distance to the free box's boundary or to the nearest wall.
#pragma once

#include <algorithm>
#include <utility>
#include <vector>

#include "augplan/map_query.hpp"

namespace explore_test {

using Box = Eigen::AlignedBox3d;

inline Box box(double x0, double y0, double z0, double x1, double y1, double z1) {
  return Box(Eigen::Vector3d(x0, y0, z0), Eigen::Vector3d(x1, y1, z1));
}

class AnalyticMap final : public augplan::MapQuery {
 public:
  AnalyticMap(Box free, std::vector<Box> walls) : free_(free), walls_(std::move(walls)) {}

  std::string backend() const override { return "analytic"; }
  double resolution() const override { return 0.1; }
  Eigen::AlignedBox3d bounds() const override {
    Box b = free_;
    for (const auto& w : walls_) b.extend(w);
    return b;
  }
  augplan::VoxelState state(const Eigen::Vector3d& p) const override {
    for (const auto& w : walls_)
      if (w.contains(p)) return augplan::VoxelState::Occupied;
    return free_.contains(p) ? augplan::VoxelState::Free : augplan::VoxelState::Unknown;
  }
  std::optional<augplan::DistanceSample> distance(const Eigen::Vector3d& p) const override {
    const auto s = state(p);
    if (s == augplan::VoxelState::Unknown) return std::nullopt;
    augplan::DistanceSample out;
    out.distance = raw(p);
    // Central differences of the exact distance: good enough for loco's collision gradient.
    const double h = 1e-4;
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d e = Eigen::Vector3d::Zero();
      e[k] = h;
      out.gradient[k] = (raw(p + e) - raw(p - e)) / (2 * h);
    }
    if (out.gradient.norm() > 1e-9) out.gradient.normalize();
    return out;
  }
  /// b inside the first scale region holding `p` (set_scale), nullopt elsewhere.
  std::optional<double> surface_scale(const Eigen::Vector3d& p) const override {
    for (const auto& [region, b] : scales_)
      if (region.contains(p)) return b;
    return std::nullopt;
  }
  /// Surfaces inside `region` report Laplace scale `b` (m), as a completion network's would.
  void set_scale(Box region, double b) { scales_.emplace_back(region, b); }

 private:
  double raw(const Eigen::Vector3d& p) const {
    for (const auto& w : walls_)
      if (w.contains(p)) return -0.05;
    if (!free_.contains(p)) return -0.05;
    const Eigen::Vector3d lo = p - free_.min(), hi = free_.max() - p;
    double d = std::min(lo.minCoeff(), hi.minCoeff());
    for (const auto& w : walls_) d = std::min(d, std::sqrt(w.squaredExteriorDistance(p)));
    return d;
  }
  Box free_;
  std::vector<Box> walls_;
  std::vector<std::pair<Box, double>> scales_;
};

/// A 6 x 6 x 3 m room, x, y in [-3, 3], z in [0, 3]: walls at x = +-3, y = -3, floor and
/// ceiling; the side y > 3 is open onto unknown space.
inline AnalyticMap open_side_room() {
  return AnalyticMap(box(-3, -3, 0, 3, 3, 3), {box(3, -3.2, -0.2, 3.2, 3.2, 3.2), box(-3.2, -3.2, -0.2, -3, 3.2, 3.2),
                                               box(-3.2, -3.2, -0.2, 3.2, -3, 3.2), box(-3.2, -3.2, -0.2, 3.2, 3.2, 0),
                                               box(-3.2, -3.2, 3, 3.2, 3.2, 3.2)});
}

}  // namespace explore_test
