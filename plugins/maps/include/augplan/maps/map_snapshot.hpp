// augplan maps — an immutable TSDF + ESDF snapshot answering augplan::MapQuery.
//
// A snapshot shares its blocks (shared_ptr<const ...>) with the mapper and with other
// snapshots: the mapper copies a block before it changes one that a snapshot still holds
// (copy-on-write), so a snapshot costs one hash entry per block plus the blocks changed
// after it was taken. All methods are const and thread-safe.
#pragma once

#include <memory>
#include <optional>
#include <unordered_map>

#include "augplan/dense_grid_index.hpp"
#include "augplan/map_query.hpp"
#include "augplan/maps/voxel_layer.hpp"

namespace augplan::maps {

/// Layer-wide constants stored with the map (and in the map file).
struct MapInfo {
  double voxel_size = 0.1;     // m
  float truncation = 0.3f;     // m
  float max_distance = 2.0f;   // m, ESDF saturation
  float min_weight = 1e-4f;    // TSDF weight below which a voxel counts as unobserved
  bool has_color = false;      // colour was integrated
  double block_size() const { return voxel_size * kVoxelsPerSide; }
};

struct BlockPair {
  std::shared_ptr<const TsdfBlock> tsdf;  // may be null (block only hallucinated by the ESDF)
  std::shared_ptr<const EsdfBlock> esdf;  // may be null (ESDF not computed yet)
};

using BlockMap = std::unordered_map<BlockIndex, BlockPair, BlockIndexHash>;

class MapSnapshot final : public MapQuery {
 public:
  MapSnapshot(MapInfo info, BlockMap blocks);
  // Not copyable: the block index points into this snapshot's own BlockMap.
  MapSnapshot(const MapSnapshot&) = delete;
  MapSnapshot& operator=(const MapSnapshot&) = delete;

  std::string backend() const override { return "tsdf"; }
  double resolution() const override { return info_.voxel_size; }
  Eigen::AlignedBox3d bounds() const override { return bounds_; }
  /// Occupied: observed with TSDF distance <= 0, or hallucinated obstacle. Free: observed with
  /// positive distance, or inside the clearing sphere. Unknown otherwise.
  VoxelState state(const Eigen::Vector3d& p_world) const override;
  /// The TSDF's own verdict: Unknown below min_weight, whatever the hallucinated spheres say.
  VoxelState observed_state(const Eigen::Vector3d& p_world) const override;
  /// ESDF distance, trilinear over the 8 surrounding voxel centres when all 8 have a distance
  /// (gradient = normalised derivative of the interpolant); the containing voxel's value
  /// (zero gradient) when only some have; nullopt where the containing voxel has none.
  std::optional<DistanceSample> distance(const Eigen::Vector3d& p_world) const override;
  /// TSDF distance of the containing voxel where it is observed (weight >= min_weight) and within
  /// the truncation band; elsewhere the ESDF value of that voxel; nullopt where it has neither.
  std::optional<double> surface_distance(const Eigen::Vector3d& p_world) const override;
  /// TsdfVoxel::scale of the containing voxel (m) where it is observed and within the truncation
  /// band; nullopt elsewhere.
  std::optional<double> surface_scale(const Eigen::Vector3d& p_world) const override;
  /// Amanatides & Woo voxel traversal (1987); returns the entry point of the first occupied
  /// (or, with unknown_blocks, unknown) voxel.
  std::optional<Eigen::Vector3d> raycast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                         double max_range, bool unknown_blocks = true) const override;

  const MapInfo& info() const { return info_; }
  const BlockMap& blocks() const { return blocks_; }
  std::size_t block_count() const { return blocks_.size(); }

  /// Voxel lookup by global voxel index; nullptr when the block is not allocated.
  const TsdfVoxel* tsdf_voxel(int x, int y, int z) const;
  /// ESDF distance at a global voxel index; nullopt when it has none.
  std::optional<float> esdf_value(int x, int y, int z) const;
  std::uint8_t esdf_flags(int x, int y, int z) const;
  VoxelState voxel_state(int x, int y, int z) const;

 private:
  const BlockPair* find(int bx, int by, int bz) const;
  /// The TSDF voxel at a global index where it is observed and within the truncation band (the
  /// voxels whose own values surface_distance and surface_scale answer with); else nullptr.
  const TsdfVoxel* band_voxel(int x, int y, int z) const;
  MapInfo info_;
  double inv_voxel_;  // 1 / voxel size, once: every point query scales by it
  BlockMap blocks_;
  Eigen::AlignedBox3d bounds_;
  // Into blocks_, unless too sparse: the planners' per-voxel queries read an array, not the hash.
  DenseGridIndex<BlockPair> dense_;
};

}  // namespace augplan::maps
