// augplan maps_octomap — incremental OctoMap building with an incremental distance field.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <vector>

#include "augplan/maps_octomap/octomap_snapshot.hpp"
#include "augplan/messages.hpp"

namespace octomap {
class OcTreeKey;
class OcTreeNode;
}  // namespace octomap

namespace augplan::maps_octomap {

struct OctomapParams {
  double resolution = 0.10;  // m, leaf edge
  double max_range = 5.0;    // m; longer rays clear space up to this range only (<= 0: unlimited)
  double prob_hit = 0.7;     // OctoMap defaults (Hornung et al. 2013)
  double prob_miss = 0.4;
  double clamping_min = 0.1192;
  double clamping_max = 0.971;
  double occupancy_threshold = 0.5;
  bool discretize = true;  // insertPointCloud(..., discretize): one ray per endpoint voxel
  bool lazy_eval = false;  // skip inner-node updates during insertion (done before snapshots)

  bool edt = true;                        // maintain the distance field
  double max_distance = 2.0;              // m, EDT clamp
  bool unknown_is_occupied = true;        // EDT treats unknown voxels as obstacles
  /// EDT waves cross Unknown voxels that are not obstacles (exact transform of the whole grid);
  /// false: distances only in known voxels, reached along them (voxblox's ESDF; IncrementalEdt).
  bool distance_through_unknown = true;
  std::optional<Eigen::AlignedBox3d> edt_box;  // distances answered only inside; none = everywhere observed
  /// m; unknown voxels this close to the robot are assumed free (voxblox's clear sphere, the same
  /// meaning as map.tsdf's clear_sphere_radius): the camera frustum is too narrow near the camera
  /// to fly otherwise. Sticky until observed; observed_state() keeps reporting them Unknown.
  /// 0 = off.
  double clear_sphere_radius = 0.0;
  /// m; unknown voxels this close to the robot are obstacles for the distance field and
  /// state() (map.tsdf's occupied_sphere_radius: voxblox's planning map), sticky until observed;
  /// observed_state() keeps reporting them Unknown. Needs `edt`. 0 = off.
  double occupied_sphere_radius = 0.0;

  /// Throws std::invalid_argument naming the inconsistent value.
  void validate() const;
  /// Log-odds an assumed-free voxel is stored with: halfway between the lower clamp and the
  /// occupancy threshold plus an odd offset, a value hit and miss updates never produce exactly,
  /// so that a snapshot can tell assumed from observed free space without a second structure.
  float assumed_free_logodds() const;
};

/// Per-call timings (ms) and sizes.
struct IntegrationStats {
  double insert_ms = 0.0;
  std::size_t points = 0;
  std::size_t misses_skipped = 0;  // misses on voxels at the lower clamp (no change, not applied)
  std::size_t hits_skipped = 0;    // hits on voxels at the upper clamp (no change, not applied)
};

/// Owns the mutable working tree and its incremental EDT. Not thread-safe; hand out
/// snapshot()s to readers.
class OctomapMapper {
 public:
  explicit OctomapMapper(const OctomapParams& params);
  ~OctomapMapper();
  OctomapMapper(const OctomapMapper&) = delete;
  OctomapMapper& operator=(const OctomapMapper&) = delete;

  const OctomapParams& params() const { return params_; }

  /// Inserts world-frame points seen from `origin` (insertPointCloud). With `hit_weights` (one
  /// per point, in [0, 1]; depth_hit_weights) an endpoint voxel's hit adds weight x the hit
  /// log-odds (its points' largest weight; below 1e-3 no hit), misses count in full.
  IntegrationStats integrate_points(const std::vector<Eigen::Vector3f>& points_world,
                                    const Eigen::Vector3d& origin_world,
                                    const std::vector<float>* hit_weights = nullptr);
  /// Back-projects a z-depth image (metres, 0 invalid) and inserts it.
  IntegrationStats integrate_depth(const Image<float>& depth, const CameraInfo& info,
                                   const Eigen::Isometry3d& T_world_camera);
  /// Inserts a point cloud given in its sensor frame (cloud.T_world_sensor).
  IntegrationStats integrate_cloud(const PointCloud& cloud);

  /// Marks the unknown voxels within clear_sphere_radius of `centre_world` as assumed free
  /// (no-op when the radius is 0 or the centre moved less than half a voxel since the last call).
  /// Returns the number of voxels marked.
  std::size_t apply_clear_sphere(const Eigen::Vector3d& centre_world);
  /// Makes the unknown voxels within occupied_sphere_radius of `centre_world` obstacles (after
  /// the clear sphere, whose voxels are free by then; no-op when the radius is 0 or the centre
  /// moved less than half a voxel). Returns the number of voxels marked.
  std::size_t apply_occupied_sphere(const Eigen::Vector3d& centre_world);

  /// Brings the distance field up to date (incremental: the voxels the tree's change detection
  /// reports since the last call). Returns the time taken (ms); 0 when the EDT is disabled.
  double update_edt();
  bool edt_stale() const { return edt_stale_; }

  /// An immutable copy of the current map; updates the EDT first when it is stale. With the
  /// distance field on, a view of it (chunks shared copy-on-write; it mirrors every voxel's
  /// state), else a copy of the tree.
  std::shared_ptr<const OctomapSnapshot> snapshot();

  /// The working tree (for inspection; do not modify). Holds the assumed-free voxels too.
  const octomap::OcTree& tree() const;
  /// A copy of the working tree without the assumed-free voxels: what the sensors observed
  /// (for saving).
  std::shared_ptr<octomap::OcTree> observed_tree() const;
  /// Bounds of everything observed so far (sensor origins and clipped ray endpoints,
  /// widened to whole voxels).
  Eigen::AlignedBox3d observed_bounds() const { return observed_; }
  std::size_t num_nodes() const;
  /// Heap memory of the tree (OcTree::memoryUsage, walks the tree) plus the EDT chunks (MB).
  double memory_mb() const;

 private:
  struct Impl;
  OctomapParams params_;
  std::unique_ptr<Impl> impl_;
  Eigen::AlignedBox3d observed_;
  bool edt_stale_ = false;
  std::optional<Eigen::Vector3d> last_sphere_centre_, last_occupied_centre_;

  float clamp_min_logodds_ = 0.0f;
  float clamp_max_logodds_ = 0.0f;

  /// The log-odds assumed-free voxels carry, when the clear sphere is on.
  std::optional<float> assumed_tag() const;
  /// Hands the state of a voxel the mapper just changed to the distance field.
  void note(const octomap::OcTreeKey& key, const octomap::OcTreeNode* node);
};

}  // namespace augplan::maps_octomap

namespace augplan::maps_octomap {

/// Computes the distance field of `tree` from scratch (max distance `max_distance` m, unknown
/// voxels as obstacles when `unknown_is_occupied`; answered only inside `box` when given).
std::shared_ptr<const DistanceField> compute_distance_field(const octomap::OcTree& tree, double max_distance,
                                                            bool unknown_is_occupied,
                                                            const std::optional<Eigen::AlignedBox3d>& box = {});

}  // namespace augplan::maps_octomap
