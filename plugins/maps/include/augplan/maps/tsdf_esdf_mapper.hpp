// augplan maps — the mutable TSDF + incremental ESDF mapper.
//
// TSDF: projective per-voxel integration (Curless & Levoy 1996; Newcombe et al. 2011,
// KinectFusion) over the allocated blocks of the current frustum band, with voxblox's
// weighting (Oleynikova et al. 2017): w = 1 / z^2 (floored), linear drop-off behind the surface,
// weighted running average, max weight. Lidar clouds are ray cast per point (voxel traversal).
// ESDF: voxblox's incremental raise/lower wavefronts over 26-connected voxels (quasi-Euclidean),
// seeded by a fixed band of TSDF voxels, with a bucketed priority queue.
//
// Frames: T_world_camera maps camera optical-frame points to the world frame. Depth is z-depth
// (m), 0 / NaN = invalid. Not thread-safe; snapshot() hands out immutable views.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "augplan/maps/map_snapshot.hpp"
#include "augplan/maps/voxel_layer.hpp"

namespace augplan::maps {

enum class ConfidenceMode { Ignore, ScaleWeight };
/// Which in-band TSDF distances are scaled to the tangent plane (MapperConfig::incidence_correction).
enum class IncidenceCorrection { Off, Both, FreeSide };

struct MapperConfig {
  double voxel_size = 0.10;          // m
  double truncation = 0.30;          // m
  double min_ray_length = 0.1;       // m, shorter returns are ignored
  double max_ray_length = 5.0;       // m, longer returns only clear (see clearing_distance)
  double max_weight = 1e4;
  double weight_floor = 1e-3;        // w = max(1 / z^2, weight_floor)
  bool use_weight_dropoff = true;    // linear drop-off from -voxel_size to -truncation
  bool carving = true;               // update free space between sensor and surface
  double clearing_distance = 0.0;    // m, >0: too-far returns carve free space up to this range
  bool clear_invalid = false;        // invalid (0) pixels also carve up to clearing_distance
  ConfidenceMode confidence_mode = ConfidenceMode::ScaleWeight;
  double confidence_b0 = 0.05;       // m, Laplace scale at which the weight halves
  /// Laplace scale b on free-space (carving) updates in front of the truncation band: weight by
  /// the probability that the surface lies beyond the band, 1 - exp(-margin / b) / 2 (margin =
  /// distance from the voxel's band edge to the predicted surface), not by the surface
  /// precision 1 / (1 + (b / b0)^2). A far prediction with b = 2 m says little about where the
  /// wall is but nearly for certain that the first metres of the ray are free.
  bool confidence_free_space = true;
  /// Depth images: scale in-band (|sdf| < truncation along the ray) distances by the cosine of
  /// the angle between the ray and the surface normal estimated from the image, so that they are
  /// distances to the surface's tangent plane, not the longer ones along an oblique ray
  /// (src/incidence.hpp). Both: on both sides of the surface. FreeSide: only in front of it
  /// (sdf > 0, the distances the planner reads), so that behind a surface the values keep their
  /// projective size and a frame that predicts the surface farther does not outweigh them more
  /// easily than before. Voxels farther in front stay at the truncation: the plane is trusted
  /// only within a truncation of the hit point. Off = projective, as voxblox.
  IncidenceCorrection incidence_correction = IncidenceCorrection::Off;
  int incidence_step = 2;              // px, half-width of the normal's difference stencil
  double incidence_min_cosine = 0.2;   // the cosine is clamped to [this, 1]
  // ESDF
  double esdf_max_distance = 2.0;    // m
  double esdf_min_distance = 0.0;    // m, fixed band |tsdf| < this; 0 = truncation
  double esdf_min_diff = 1e-3;       // m, smaller TSDF changes of fixed voxels are ignored
  /// k >= 0: a fixed-band voxel's ESDF source value is its TSDF distance minus k times its
  /// voxels' weight-averaged Laplace scale b (from Laplace-scale confidence images; measured
  /// depth without confidence has b = 0), so surfaces known only from uncertain predictions are
  /// k b nearer to the planner than the prediction's mean (P(nearer) = exp(-k) / 2), while
  /// measured ones stay where they are. The TSDF itself (state, mesh, files) is unchanged. 0 = off.
  double esdf_uncertainty_scales = 0.0;
  double min_weight = 1e-4;          // TSDF weight for "observed"
  double occupied_sphere_radius = 3.0;  // m, unknown voxels this close to the robot become obstacles
  double clear_sphere_radius = 0.0;     // m, unknown voxels this close become free (0 = off)

  /// Throws std::invalid_argument naming the field for inconsistent values.
  void validate() const;
  double fixed_band() const { return esdf_min_distance > 0 ? esdf_min_distance : truncation; }
};

/// One depth frame. Pointers are borrowed for the duration of integrate_depth().
struct DepthFrame {
  const float* depth = nullptr;  // width * height, row-major, z-depth m
  int width = 0, height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
  const std::uint8_t* bgr = nullptr;     // optional, width * height * 3, same pixel grid
  const float* confidence = nullptr;     // optional, width * height
  enum class ConfidenceKind { None, LaplaceScale, Weight } confidence_kind = ConfidenceKind::None;
};

struct IntegrationStats {
  double ms = 0;
  std::size_t blocks_in_band = 0;     // blocks visited this frame
  std::size_t blocks_allocated = 0;   // newly allocated this frame
  std::size_t voxels_updated = 0;
};

struct EsdfStats {
  double ms = 0;
  std::size_t blocks_updated = 0;
  std::size_t voxels_changed = 0;   // fixed / observed changes seeded from the TSDF
  std::size_t raised = 0, lowered = 0;
};

class TsdfEsdfMapper {
 public:
  explicit TsdfEsdfMapper(const MapperConfig& config);
  ~TsdfEsdfMapper();
  TsdfEsdfMapper(const TsdfEsdfMapper&) = delete;
  TsdfEsdfMapper& operator=(const TsdfEsdfMapper&) = delete;

  const MapperConfig& config() const { return config_; }

  IntegrationStats integrate_depth(const DepthFrame& frame);
  /// Points in the sensor frame; colours (B, G, R) empty or one per point.
  IntegrationStats integrate_points(const std::vector<Eigen::Vector3f>& points_sensor,
                                    const std::vector<std::array<std::uint8_t, 3>>& colors,
                                    const Eigen::Isometry3d& T_world_sensor);

  /// Brings the ESDF up to date with every TSDF change since the last call. `robot` (world
  /// frame) centres the occupied / clearing spheres; none = no spheres this time.
  EsdfStats update_esdf(const std::optional<Eigen::Vector3d>& robot);
  /// Throws the ESDF away and recomputes it from the whole TSDF (tests, after loading).
  EsdfStats recompute_esdf();

  /// Immutable view of the current map (cheap: shares blocks).
  std::shared_ptr<const MapSnapshot> snapshot();

  std::size_t tsdf_block_count() const;
  std::size_t esdf_block_count() const;
  /// Bytes of voxel payload held by the mapper (TSDF + ESDF blocks), excluding snapshots.
  std::size_t voxel_bytes() const;

  struct Impl;

 private:
  MapperConfig config_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace augplan::maps
