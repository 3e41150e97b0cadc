#include "augplan/maps_octomap/distance_field.hpp"

#include <algorithm>
#include <cmath>

namespace augplan::maps_octomap {

VoxelIndex DistanceField::voxel_of(const Eigen::Vector3d& p) const {
  return {static_cast<int>(std::floor(p.x() / resolution)), static_cast<int>(std::floor(p.y() / resolution)),
          static_cast<int>(std::floor(p.z() / resolution))};
}

Occupancy DistanceField::occupancy(const VoxelIndex& v) const {
  const DistanceChunk* ch = chunk(chunk_of(v));
  return ch ? ch->occupancy(cell_of(v)) : Occupancy::Unknown;
}

std::optional<double> DistanceField::distance(const VoxelIndex& v) const {
  const DistanceChunk* ch = chunk(chunk_of(v));
  if (!ch) return std::nullopt;
  if (box && !box->contains(((v.cast<double>().array() + 0.5) * resolution).matrix())) return std::nullopt;
  return std::min(static_cast<double>(ch->distance[cell_of(v)]) * resolution, max_distance);
}

}  // namespace augplan::maps_octomap
