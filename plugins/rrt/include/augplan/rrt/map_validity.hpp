// augplan rrt — what a planner may fly through: points and straight segments checked on a map.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "augplan/map_query.hpp"

namespace augplan::rrt {

/// Why a point is not valid (or Valid).
enum class PointCheck { Valid, OutsideBounds, Unknown, Occupied, TooClose };

const char* to_string(PointCheck c);

/// Validity of points and segments on a map (world frame, metres). A point is valid when it
/// lies inside `bounds` (the map's bounds, optionally narrowed), its voxel is known and not
/// occupied, and its ESDF distance exceeds `collision_radius`. Unknown space counts as occupied;
/// a missing distance (nullopt) is invalid. Segments are checked at points at most `step` apart
/// (default: half the map resolution), so no voxel along a segment is skipped.
///
/// Holds a reference to the map: the MapQuery must outlive this object. Thread-safe (const).
class MapValidity {
 public:
  /// `bounds`: the region to plan in; it is intersected with the map's bounds.
  /// `step` <= 0 means resolution / 2.
  MapValidity(const MapQuery& map, double collision_radius,
              std::optional<Eigen::AlignedBox3d> bounds = std::nullopt, double step = 0.0);

  PointCheck check(const Eigen::Vector3d& p_world) const;
  bool valid(const Eigen::Vector3d& p_world) const { return check(p_world) == PointCheck::Valid; }
  /// True when every sample of a -> b (both ends included) is valid.
  bool segment_valid(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;
  /// Fraction in [0, 1) of the last valid sample before the first invalid one along a -> b
  /// (a itself is not checked), or nullopt when the whole segment after `a` is valid.
  std::optional<double> first_invalid(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;
  /// Human-readable reason, e.g. "outside the planning bounds" or "ESDF distance 0.12 m <= 0.40 m".
  std::string explain(const Eigen::Vector3d& p_world) const;

  const Eigen::AlignedBox3d& bounds() const { return bounds_; }
  double step() const { return step_; }
  double collision_radius() const { return radius_; }
  const MapQuery& map() const { return map_; }

 private:
  const MapQuery& map_;
  double radius_;
  Eigen::AlignedBox3d bounds_;
  double step_;
};

}  // namespace augplan::rrt
