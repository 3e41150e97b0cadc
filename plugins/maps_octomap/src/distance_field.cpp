#include "augplan/maps_octomap/distance_field.hpp"

#include <algorithm>
#include <cmath>

namespace augplan::maps_octomap {

void DistanceField::index_chunks() {
  dense_ = {};
  if (chunks.empty()) return;
  Eigen::Vector3i lo = chunks.begin()->first, hi = lo;
  for (const auto& [c, p] : chunks) {
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  if (dense_.reset({lo.x(), lo.y(), lo.z()}, {hi.x(), hi.y(), hi.z()}, chunks.size()))
    for (const auto& [c, p] : chunks) dense_.set(c.x(), c.y(), c.z(), p.get());
}

std::optional<VoxelIndex> DistanceField::voxel_of(const Eigen::Vector3d& p) const {
  // Exactly OcTree::coordToKeyChecked(point3d): the coordinate as float, times 1 / resolution.
  const double factor = 1.0 / resolution;
  VoxelIndex v;
  for (int a = 0; a < 3; ++a) {
    const double f = std::floor(factor * static_cast<double>(static_cast<float>(p[a])));
    if (!(f >= -32768.0 && f < 32768.0)) return std::nullopt;  // also NaN
    v[a] = static_cast<int>(f);
  }
  return v;
}

bool DistanceField::hallucinated(const VoxelIndex& v) const {
  const DistanceChunk* ch = chunk(chunk_of(v));
  return ch && ch->hallucinated(cell_of(v));
}

bool DistanceField::assumed_free(const VoxelIndex& v) const {
  const DistanceChunk* ch = chunk(chunk_of(v));
  return ch && (ch->flags[cell_of(v)] & DistanceChunk::kAssumedFree);
}

Occupancy DistanceField::occupancy(const VoxelIndex& v) const {
  const DistanceChunk* ch = chunk(chunk_of(v));
  return ch ? ch->occupancy(cell_of(v)) : Occupancy::Unknown;
}

std::optional<double> DistanceField::distance(const VoxelIndex& v) const {
  const DistanceChunk* ch = chunk(chunk_of(v));
  if (!ch) return std::nullopt;
  if (box && !box->contains(((v.cast<double>().array() + 0.5) * resolution).matrix())) return std::nullopt;
  const int i = cell_of(v);
  if (!through_unknown && !unknown_is_occupied && ch->occupancy(i) == Occupancy::Unknown && !ch->hallucinated(i))
    return std::nullopt;
  const std::int32_t sq = ch->sqdist[i];
  return sq == DistanceChunk::kFar ? max_distance : std::min(std::sqrt(static_cast<double>(sq)) * resolution, max_distance);
}

}  // namespace augplan::maps_octomap
