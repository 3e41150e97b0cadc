// augplan — the query interface every map backend answers (TSDF/ESDF, OctoMap, ...).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>

namespace augplan {

enum class VoxelState : unsigned char { Unknown = 0, Free = 1, Occupied = 2 };

const char* to_string(VoxelState s);

/// Result of a distance query. `distance` is the signed Euclidean distance (m) to the nearest
/// occupied space (negative inside obstacles); `gradient` points away from obstacles
/// (d distance / d position), unit length where defined.
struct DistanceSample {
  double distance = 0.0;
  Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
};

/// Read-only map queries, all in the world frame, metres.
///
/// Contract: an object reached through a MapHandle never changes; all methods are const and
/// safe to call from several threads at once. Unknown space is reported as Unknown, never as
/// Free; distance() returns nullopt where the map has no distance (unobserved, outside).
class MapQuery {
 public:
  virtual ~MapQuery();

  /// Backend name, e.g. "tsdf" or "octomap".
  virtual std::string backend() const = 0;
  /// Edge length of a voxel (m).
  virtual double resolution() const = 0;
  /// Axis-aligned bounds of the observed/allocated part of the map: every voxel whose
  /// observed_state() is not Unknown lies inside it (plan.local_explorer's guide scans only this
  /// box for obstacles).
  virtual Eigen::AlignedBox3d bounds() const = 0;
  /// State of the voxel containing `p_world`.
  virtual VoxelState state(const Eigen::Vector3d& p_world) const = 0;
  /// State of the voxel containing `p_world` as measured by the sensors alone: Unknown wherever
  /// state() reports Free or Occupied only from a map-side assumption (e.g. map.tsdf's occupied
  /// or cleared sphere of unobserved space around the robot). Exploration planners use it to tell
  /// space they have seen from space they assumed. Default: state().
  virtual VoxelState observed_state(const Eigen::Vector3d& p_world) const;
  /// Distance (and gradient when available; trilinear where the backend supports it).
  virtual std::optional<DistanceSample> distance(const Eigen::Vector3d& p_world) const = 0;
  /// The backend's most accurate signed distance to the nearest observed surface at the voxel of
  /// `p_world` (m), for map-quality evaluation: a TSDF backend answers with its (projective,
  /// truncated) TSDF value where it observed the voxel, which near surfaces is more accurate
  /// than the propagated ESDF. Default: distance()->distance. nullopt where unobserved.
  virtual std::optional<double> surface_distance(const Eigen::Vector3d& p_world) const;
  /// Laplace scale b (m) of the depth that placed the surface at the voxel of `p_world`: the
  /// surface lies within k b of where the map puts it with probability 1 - exp(-k). map.tsdf
  /// answers for a voxel observed within its truncation band: the weight-averaged b of the
  /// updates it received (2 mm steps, up to 0.51 m; 0 for depth without Laplace confidence).
  /// Default, and away from surfaces: nullopt (the backend keeps no such scale).
  virtual std::optional<double> surface_scale(const Eigen::Vector3d& p_world) const;
  /// First non-free point along the ray (occupied or, when `unknown_blocks`, unknown),
  /// within `max_range` metres. Default: voxel-size steps through state().
  virtual std::optional<Eigen::Vector3d> raycast(const Eigen::Vector3d& origin,
                                                 const Eigen::Vector3d& direction,
                                                 double max_range,
                                                 bool unknown_blocks = true) const;
};

}  // namespace augplan
