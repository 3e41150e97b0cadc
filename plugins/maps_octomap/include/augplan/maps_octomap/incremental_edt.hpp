// augplan maps_octomap — an incremental Euclidean distance transform over sparse voxel chunks.
#pragma once

#include <memory>
#include <vector>

#include "augplan/maps_octomap/distance_field.hpp"

namespace augplan::maps_octomap {

/// The dynamic brushfire of Lau, Sprunk & Burgard ("Efficient grid-based spatial representations
/// for robot navigation in dynamic environments", RAS 2013; the algorithm of DynamicEDT3D), on
/// 8^3-voxel chunks allocated where observations arrive, 26-connected. Each voxel keeps its
/// nearest obstacle; a new obstacle starts a lower wave, a removed one a raise wave that clears
/// the voxels that pointed to it before the neighbouring obstacles lower into them again.
///
/// Obstacles: Occupied voxels and, with `unknown_is_occupied`, Unknown ones - including every
/// voxel of a chunk not allocated yet, so allocating a chunk changes no distance. Distances are
/// between voxel centres, in voxels internally, clamped at max_distance.
///
/// With `through_unknown` false (voxblox's ESDF, which holds distances in observed voxels
/// only) the waves do not enter Unknown voxels that are not obstacles: such a voxel has no
/// distance, a distance reaches a voxel along known (or hallucinated) voxels only, and a voxel
/// that becomes known is lowered into by its neighbours. The distance is still Euclidean to the
/// obstacle found. With it true, distances are those of the whole grid (DynamicEDT3D's).
///
/// Chunks are shared copy-on-write with the DistanceField views handed out by field(): a view
/// stays valid and unchanged while this object goes on updating. Not thread-safe itself.
class IncrementalEdt {
 public:
  /// Throws std::invalid_argument when max_distance / resolution exceeds 1000 voxels (the wave
  /// queue holds a bucket per squared voxel distance: a million of them at that limit).
  IncrementalEdt(double resolution, double max_distance, bool unknown_is_occupied, bool through_unknown = true);
  ~IncrementalEdt();

  /// Records the current occupancy of voxel v (and whether it is only assumed free, whether its
  /// log-odds sit at the lower / upper clamp); the distances follow at the next update().
  void set(const VoxelIndex& v, Occupancy state, bool assumed_free = false, bool saturated_free = false,
           bool saturated_occupied = false);
  /// The flags of voxel v (DistanceChunk::flags; 0 = Unknown when its chunk is not allocated).
  std::uint8_t flags(const VoxelIndex& v) const;
  /// The occupied sphere (map.tsdf's occupied_sphere_radius, voxblox's planning map): every
  /// Unknown voxel whose centre lies within `radius` m of `centre` becomes an obstacle
  /// (hallucinated), sticky until the voxel is observed (set() with a known state). Known
  /// voxels, the clear sphere's assumed-free ones included, are left alone. Returns the number
  /// of voxels marked.
  std::size_t hallucinate(const Eigen::Vector3d& centre, double radius);
  /// Propagates every change since the last update. Returns the number of voxels processed.
  std::size_t update();

  /// An immutable view of the current state (call update() first for current distances),
  /// answering distances only inside `box` when given.
  std::shared_ptr<const DistanceField> field(const std::optional<Eigen::AlignedBox3d>& box = {}) const;
  double memory_mb() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace augplan::maps_octomap
