// Analytic MapQuery implementations with exact distances and gradients for trajectory tests.
#pragma once

#include <cmath>
#include <optional>
#include <string>

#include "augplan/map_query.hpp"

namespace augplan::test {

/// A solid sphere in free space; distance() is exact, optionally unknown for x > unknown_x.
class SphereMap final : public MapQuery {
 public:
  SphereMap(Eigen::Vector3d centre, double radius, double unknown_x = 1e9)
      : centre_(centre), radius_(radius), unknown_x_(unknown_x) {}
  std::string backend() const override { return "test_sphere"; }
  double resolution() const override { return 0.1; }
  Eigen::AlignedBox3d bounds() const override {
    return Eigen::AlignedBox3d(Eigen::Vector3d(-20, -20, -20), Eigen::Vector3d(20, 20, 20));
  }
  VoxelState state(const Eigen::Vector3d& p) const override {
    if (p.x() > unknown_x_) return VoxelState::Unknown;
    return (p - centre_).norm() < radius_ ? VoxelState::Occupied : VoxelState::Free;
  }
  std::optional<DistanceSample> distance(const Eigen::Vector3d& p) const override {
    if (p.x() > unknown_x_) return std::nullopt;
    const Eigen::Vector3d r = p - centre_;
    DistanceSample s;
    s.distance = r.norm() - radius_;
    s.gradient = r.norm() > 1e-12 ? Eigen::Vector3d(r.normalized()) : Eigen::Vector3d::UnitZ();
    return s;
  }

 private:
  Eigen::Vector3d centre_;
  double radius_, unknown_x_;
};

}  // namespace augplan::test
