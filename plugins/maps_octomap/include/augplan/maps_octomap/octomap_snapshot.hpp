// augplan maps_octomap — an immutable OctoMap + distance field answering MapQuery.
#pragma once

#include <memory>
#include <optional>

#include "augplan/map_query.hpp"
#include "augplan/maps_octomap/distance_field.hpp"

namespace octomap {
class OcTree;
}

namespace augplan::maps_octomap {

/// Read-only view of one OctoMap state: a distance field that mirrors every voxel's state (the
/// mapper's snapshots; its chunks shared copy-on-write with the mapper) and/or a tree that nobody
/// modifies any more (a loaded map; a mapper without distance field). Every method is const and
/// safe to call from several threads while the mapper integrates the next frame.
///
/// Semantics (world frame, metres):
///  * state(): the voxel containing p — never observed = Unknown, else occupied iff its
///    occupancy probability exceeds the tree's threshold (OcTree::isNodeOccupied; from the
///    field's mirror when there is one, else the tree's leaf).
///  * distance(): nullopt in Unknown space and outside the distance field (its chunks, and its
///    box when one was given). Otherwise the distance between voxel centres to the nearest
///    obstacle voxel (IncrementalEdt: Lau et al.'s dynamic brushfire, as DynamicEDT3D), trilinearly
///    interpolated between the 8 surrounding voxel centres (the containing voxel's value where
///    a neighbour has no value), clamped at max_distance. Occupied voxels are 0:
///    OctoMap stores surfaces, not interiors (the space behind a surface is Unknown), so the
///    distance is never negative. When the field was computed with unknown-as-occupied, the
///    distance in free space is to the nearest occupied *or unknown* voxel (conservative).
///    gradient: central differences of the voxel values around the containing voxel (one-sided
///    at the field's border), normalised; zero where flat (e.g. beyond max_distance).
///  * raycast(): the ray's entry point into the first blocking voxel (occupied; unknown when
///    unknown_blocks), stepping voxel by voxel as OcTree::castRay does.
///    Unknown voxels the mapper's occupied sphere made obstacles are Occupied.
///  * observed_state(): as state(), except that voxels the mapper assumed free (its clear sphere,
///    stored with the log-odds `assumed_free_logodds`) or occupied (its occupied sphere) are
///    Unknown.
class OctomapSnapshot final : public MapQuery {
 public:
  /// `observed_bounds`: bounds() of this map (e.g. accumulated by the mapper); when empty, the
  /// tree's metric bounds are used. `field` may be null (no distances), `tree` too when the
  /// field is given (a mapper's field mirrors the states); not both.
  /// `assumed_free_logodds`: the value OctomapParams::assumed_free_logodds() marks assumed-free
  /// leaves with (none: every node was observed).
  OctomapSnapshot(std::shared_ptr<const octomap::OcTree> tree, std::shared_ptr<const DistanceField> field,
                  Eigen::AlignedBox3d observed_bounds = {},
                  std::optional<float> assumed_free_logodds = std::nullopt);
  ~OctomapSnapshot() override;

  std::string backend() const override { return "octomap"; }
  double resolution() const override;
  Eigen::AlignedBox3d bounds() const override { return bounds_; }
  VoxelState state(const Eigen::Vector3d& p_world) const override;
  VoxelState observed_state(const Eigen::Vector3d& p_world) const override;
  std::optional<DistanceSample> distance(const Eigen::Vector3d& p_world) const override;
  std::optional<Eigen::Vector3d> raycast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                         double max_range, bool unknown_blocks = true) const override;

  /// The tree, when the snapshot holds one (a loaded map, or a mapper without distance field);
  /// null when the field answers everything.
  const octomap::OcTree* tree() const { return tree_.get(); }
  const std::shared_ptr<const DistanceField>& distance_field() const { return field_; }

 private:
  std::optional<Eigen::Vector3d> raycast_field(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                                               double max_range, bool unknown_blocks) const;

  std::shared_ptr<const octomap::OcTree> tree_;
  std::shared_ptr<const DistanceField> field_;
  Eigen::AlignedBox3d bounds_;
  std::optional<float> assumed_free_logodds_;
};

}  // namespace augplan::maps_octomap
