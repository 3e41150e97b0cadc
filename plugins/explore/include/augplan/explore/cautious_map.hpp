// augplan explore — a map view whose distances assume uncertain surfaces are nearer than mapped.
//
// Where the depth that placed a surface came with a Laplace scale b (a completion network's
// confidence, MapQuery::surface_scale), the surface lies within k b of where the map puts it
// with probability 1 - exp(-k). The view answers distance() as if that surface were k b nearer:
// d - k b, b read at the nearest surface point p - d * gradient. Everything else is the wrapped
// map's answer. Surfaces without a scale (measured, or a backend that keeps none) are where the
// map puts them, so over such a map the view is the map itself.
//
// Unlike map.tsdf's esdf_uncertainty_scales (which moves the ESDF's sources for every consumer,
// and so closes doors whose frames are uncertain), the view is the planner's choice per query:
// plan.local_explorer optimises its plans in it and still flies a plan that passes only in the
// map's own distances.
#pragma once

#include "augplan/map_query.hpp"

namespace augplan::explore {

class CautiousMap final : public MapQuery {
 public:
  /// `map` must outlive the view; `scales` = k >= 0 (0: the view answers as the map).
  CautiousMap(const MapQuery& map, double scales) : map_(map), scales_(scales) {}

  std::string backend() const override { return map_.backend(); }
  double resolution() const override { return map_.resolution(); }
  Eigen::AlignedBox3d bounds() const override { return map_.bounds(); }
  VoxelState state(const Eigen::Vector3d& p) const override { return map_.state(p); }
  VoxelState observed_state(const Eigen::Vector3d& p) const override { return map_.observed_state(p); }
  /// The map's distance less k b of the nearest surface (its gradient unchanged); the map's own
  /// answer where it is not positive, has no gradient, or the surface there has no scale.
  std::optional<DistanceSample> distance(const Eigen::Vector3d& p) const override;
  std::optional<double> surface_distance(const Eigen::Vector3d& p) const override { return map_.surface_distance(p); }
  std::optional<double> surface_scale(const Eigen::Vector3d& p) const override { return map_.surface_scale(p); }
  std::optional<Eigen::Vector3d> raycast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                         double max_range, bool unknown_blocks = true) const override {
    return map_.raycast(origin, direction, max_range, unknown_blocks);
  }

 private:
  const MapQuery& map_;
  double scales_;
};

}  // namespace augplan::explore
