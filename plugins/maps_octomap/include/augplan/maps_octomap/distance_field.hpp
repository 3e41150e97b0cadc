// augplan maps_octomap — an immutable, chunked copy of the occupancy states and the distance
// transform of an OctoMap, shared chunk by chunk between snapshots.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <unordered_map>

#include "augplan/dense_grid_index.hpp"

namespace augplan::maps_octomap {

/// Integer voxel coordinates: voxel (i, j, k) has its centre at ((i, j, k) + 0.5) * resolution,
/// i.e. OctoMap's key minus 32768 (tree depth 16).
using VoxelIndex = Eigen::Vector3i;

/// Occupancy of a voxel as the tree answers it (no node = Unknown).
enum class Occupancy : std::uint8_t { Unknown = 0, Free = 1, Occupied = 2 };

/// 8^3 voxels: their occupancy and, per voxel, the distance to the nearest obstacle voxel and
/// where that obstacle is (relative, in voxels). Obstacles are the occupied voxels and, when the
/// field treats unknown as occupied, the unknown ones.
struct DistanceChunk {
  static constexpr int kSide = 8;
  static constexpr int kCells = kSide * kSide * kSide;
  /// Squared distance of a voxel with no obstacle within the clamp.
  static constexpr std::int32_t kFar = 0x7fffffff;
  /// Flag bits: the occupancy, assumed free (the mapper's clear sphere), raise and queued
  /// (during an update only), saturated free / occupied (the tree's log-odds at the lower / upper
  /// clamp: a miss / a hit changes nothing, so the mapper skips it) and hallucinated (an unknown
  /// voxel the mapper's occupied sphere made an obstacle, until observed).
  static constexpr std::uint8_t kStateMask = 0x3, kAssumedFree = 0x4, kRaise = 0x8, kSaturatedFree = 0x10,
                                kHallucinated = 0x20, kQueued = 0x40, kSaturatedOccupied = 0x80;

  std::array<std::int32_t, kCells> sqdist;            // squared voxels (voxel centre to voxel centre)
  std::array<std::array<std::int16_t, 3>, kCells> obstacle;  // nearest obstacle - this voxel
  std::array<std::uint8_t, kCells> flags;             // Occupancy | kAssumedFree | kRaise | ...
  int unmarked = kCells;                               // Unknown voxels not hallucinated

  static int local_index(int x, int y, int z) { return (z * kSide + y) * kSide + x; }
  Occupancy occupancy(int cell) const { return static_cast<Occupancy>(flags[cell] & kStateMask); }
  bool hallucinated(int cell) const { return flags[cell] & kHallucinated; }
};

struct ChunkIndexHash {
  std::size_t operator()(const Eigen::Vector3i& c) const {
    // Three large primes (Teschner et al. 2003, spatial hashing).
    const auto u = [](int a) { return static_cast<std::uint32_t>(a); };  // wraps, no signed overflow
    return static_cast<std::size_t>((u(c.x()) * 73856093u) ^ (u(c.y()) * 19349663u) ^ (u(c.z()) * 83492791u));
  }
};

using ChunkMap = std::unordered_map<Eigen::Vector3i, std::shared_ptr<const DistanceChunk>, ChunkIndexHash>;

inline Eigen::Vector3i chunk_of(const VoxelIndex& v) {
  return {v.x() >> 3, v.y() >> 3, v.z() >> 3};  // arithmetic shift: floor division by 8
}
inline int cell_of(const VoxelIndex& v) { return DistanceChunk::local_index(v.x() & 7, v.y() & 7, v.z() & 7); }

/// The field at one moment. Immutable after construction; thread-safe to read.
/// Voxels of chunks that were never touched by an observation are Unknown and have no distance.
struct DistanceField {
  double resolution = 0.0;   // m
  double max_distance = 0.0; // m, distances are clamped here
  bool unknown_is_occupied = true;
  /// False: Unknown voxels that are not obstacles hold no distance (IncrementalEdt's
  /// through_unknown).
  bool through_unknown = true;
  /// When set, distances are answered only inside this box (map.octomap's edt_bounds).
  std::optional<Eigen::AlignedBox3d> box;
  ChunkMap chunks;

  /// Indexes `chunks` in a DenseGridIndex over their bounding box, so that chunk() - every voxel
  /// query of a planner - is an array read instead of a hash lookup. Call it after the last
  /// change to `chunks` (the index holds pointers to their chunks); without it (or with chunks
  /// too far apart) chunk() looks up by hash, with the same answers.
  void index_chunks();
  const DistanceChunk* chunk(const Eigen::Vector3i& c) const {
    if (!dense_.empty()) return dense_.find(c.x(), c.y(), c.z());
    const auto it = chunks.find(c);
    return it == chunks.end() ? nullptr : it->second.get();
  }
  /// The voxel containing p; nullopt for a non-finite p or one outside OctoMap's key range
  /// (2^15 voxels from the origin per axis).
  std::optional<VoxelIndex> voxel_of(const Eigen::Vector3d& p_world) const;
  Occupancy occupancy(const VoxelIndex& v) const;
  /// Whether voxel v is free only by the mapper's assumption (clear sphere).
  bool assumed_free(const VoxelIndex& v) const;
  /// Whether voxel v is Unknown but an obstacle by the mapper's occupied sphere.
  bool hallucinated(const VoxelIndex& v) const;
  /// Distance (m, clamped at max_distance) at the centre of voxel v; nullopt outside the
  /// allocated chunks or the box, and at a voxel that holds none (through_unknown false).
  std::optional<double> distance(const VoxelIndex& v) const;

 private:
  DenseGridIndex<DistanceChunk> dense_;  // into `chunks`' shared chunks, or empty
};

}  // namespace augplan::maps_octomap
