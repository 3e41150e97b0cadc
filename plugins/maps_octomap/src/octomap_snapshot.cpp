#include "augplan/maps_octomap/octomap_snapshot.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace augplan::maps_octomap {

namespace {

octomap::point3d to_octo(const Eigen::Vector3d& p) {
  return {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())};
}

Eigen::AlignedBox3d tree_bounds(const octomap::OcTree& tree) {
  if (tree.size() == 0) return {};
  double x0, y0, z0, x1, y1, z1;
  tree.getMetricMin(x0, y0, z0);
  tree.getMetricMax(x1, y1, z1);
  return Eigen::AlignedBox3d(Eigen::Vector3d(x0, y0, z0), Eigen::Vector3d(x1, y1, z1));
}

}  // namespace

OctomapSnapshot::OctomapSnapshot(std::shared_ptr<const octomap::OcTree> tree,
                                 std::shared_ptr<const DistanceField> field, Eigen::AlignedBox3d observed_bounds,
                                 std::optional<float> assumed_free_logodds)
    : tree_(std::move(tree)), field_(std::move(field)), assumed_free_logodds_(assumed_free_logodds) {
  if (!tree_ && !field_) throw std::invalid_argument("OctomapSnapshot needs a tree or a distance field");
  bounds_ = observed_bounds.isEmpty() && tree_ ? tree_bounds(*tree_) : observed_bounds;
}

OctomapSnapshot::~OctomapSnapshot() = default;

double OctomapSnapshot::resolution() const { return field_ ? field_->resolution : tree_->getResolution(); }

namespace {
VoxelState to_state(Occupancy o) {
  return o == Occupancy::Occupied ? VoxelState::Occupied : o == Occupancy::Free ? VoxelState::Free : VoxelState::Unknown;
}
}  // namespace

VoxelState OctomapSnapshot::state(const Eigen::Vector3d& p) const {
  if (field_) {
    const auto v = field_->voxel_of(p);
    if (!v) return VoxelState::Unknown;
    const Occupancy o = field_->occupancy(*v);
    // The occupied sphere's obstacles (map.tsdf's hallucinated voxels).
    if (o == Occupancy::Unknown && field_->hallucinated(*v)) return VoxelState::Occupied;
    return to_state(o);
  }
  octomap::OcTreeKey key;
  if (!tree_->coordToKeyChecked(to_octo(p), key)) return VoxelState::Unknown;
  const octomap::OcTreeNode* node = tree_->search(key);
  if (!node) return VoxelState::Unknown;
  return tree_->isNodeOccupied(node) ? VoxelState::Occupied : VoxelState::Free;
}

VoxelState OctomapSnapshot::observed_state(const Eigen::Vector3d& p) const {
  if (field_) {
    const auto v = field_->voxel_of(p);
    if (!v || field_->assumed_free(*v) || field_->hallucinated(*v)) return VoxelState::Unknown;
    return to_state(field_->occupancy(*v));
  }
  octomap::OcTreeKey key;
  if (!tree_->coordToKeyChecked(to_octo(p), key)) return VoxelState::Unknown;
  const octomap::OcTreeNode* node = tree_->search(key);
  if (!node || (assumed_free_logodds_ && node->getLogOdds() == *assumed_free_logodds_)) return VoxelState::Unknown;
  return tree_->isNodeOccupied(node) ? VoxelState::Occupied : VoxelState::Free;
}

std::optional<DistanceSample> OctomapSnapshot::distance(const Eigen::Vector3d& p) const {
  if (!field_) return std::nullopt;
  if (state(p) == VoxelState::Unknown) return std::nullopt;
  const DistanceField& g = *field_;
  const double res = g.resolution;
  const std::optional<VoxelIndex> cv = g.voxel_of(p);
  if (!cv) return std::nullopt;
  const VoxelIndex c = *cv;
  const std::optional<double> centre = g.distance(c);
  if (!centre) return std::nullopt;

  DistanceSample s;
  // Continuous voxel coordinate: integers are voxel centres.
  const Eigen::Vector3d f = p / res - Eigen::Vector3d::Constant(0.5);
  const VoxelIndex v0(static_cast<int>(std::floor(f.x())), static_cast<int>(std::floor(f.y())),
                      static_cast<int>(std::floor(f.z())));
  double d = 0.0;
  bool all = true;
  for (int n = 0; n < 8 && all; ++n) {
    const VoxelIndex v = v0 + VoxelIndex(n & 1, (n >> 1) & 1, (n >> 2) & 1);
    const std::optional<double> dv = g.distance(v);
    if (!dv) {
      all = false;
      break;
    }
    const Eigen::Vector3d t = f - v0.cast<double>();
    d += ((n & 1) ? t.x() : 1 - t.x()) * (((n >> 1) & 1) ? t.y() : 1 - t.y()) * (((n >> 2) & 1) ? t.z() : 1 - t.z()) * *dv;
  }
  s.distance = all ? d : *centre;  // the containing voxel's value where a neighbour has none
  // Central differences of the voxel values around the containing voxel.
  for (int a = 0; a < 3; ++a) {
    const VoxelIndex step = VoxelIndex::Unit(a);
    const std::optional<double> lo = g.distance(c - step), hi = g.distance(c + step);
    const int span = (lo ? 1 : 0) + (hi ? 1 : 0);
    s.gradient[a] = span ? (hi.value_or(*centre) - lo.value_or(*centre)) / (span * res) : 0.0;
  }
  const double n = s.gradient.norm();
  s.gradient = n > 1e-9 ? Eigen::Vector3d(s.gradient / n) : Eigen::Vector3d::Zero();
  return s;
}

std::optional<Eigen::Vector3d> OctomapSnapshot::raycast(const Eigen::Vector3d& origin,
                                                        const Eigen::Vector3d& direction, double max_range,
                                                        bool unknown_blocks) const {
  const double dn = direction.norm();
  if (!(dn > 1e-12) || !(max_range > 0.0)) return std::nullopt;
  const Eigen::Vector3d dir = direction / dn;
  const VoxelState s0 = state(origin);
  if (s0 == VoxelState::Occupied || (s0 == VoxelState::Unknown && unknown_blocks)) return origin;

  if (field_) return raycast_field(origin, dir, max_range, unknown_blocks);
  octomap::point3d end;
  const bool hit_occupied = tree_->castRay(to_octo(origin), to_octo(dir), end, !unknown_blocks, max_range);
  const Eigen::Vector3d c(end.x(), end.y(), end.z());
  if (!hit_occupied) {
    // castRay also returns false at max range; an unknown hit lies within range.
    if (!unknown_blocks || (c - origin).norm() > max_range) return std::nullopt;
    if (tree_->search(end) != nullptr) return std::nullopt;
  }
  // Entry point of the ray into the blocking voxel (slab method).
  const double h = 0.5 * tree_->getResolution();
  double t_entry = 0.0;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(dir[a]) < 1e-12) continue;
    const double t0 = (c[a] - h - origin[a]) / dir[a], t1 = (c[a] + h - origin[a]) / dir[a];
    t_entry = std::max(t_entry, std::min(t0, t1));
  }
  if (t_entry > max_range) return std::nullopt;
  return Eigen::Vector3d(origin + t_entry * dir);
}

std::optional<Eigen::Vector3d> OctomapSnapshot::raycast_field(const Eigen::Vector3d& origin,
                                                              const Eigen::Vector3d& dir, double max_range,
                                                              bool unknown_blocks) const {
  // Voxel traversal (Amanatides & Woo, Eurographics 1987), as OcTree::castRay steps, from the
  // origin's voxel (known not to block) until a blocking voxel or max_range.
  const DistanceField& g = *field_;
  const double res = g.resolution;
  std::optional<VoxelIndex> cur = g.voxel_of(origin);
  if (!cur) return std::nullopt;
  VoxelIndex v = *cur, step;
  Eigen::Vector3d t_max, t_delta;
  for (int a = 0; a < 3; ++a) {
    step[a] = dir[a] > 0 ? 1 : (dir[a] < 0 ? -1 : 0);
    const double boundary = (v[a] + (step[a] > 0 ? 1 : 0)) * res;
    t_max[a] = step[a] != 0 ? (boundary - origin[a]) / dir[a] : std::numeric_limits<double>::infinity();
    t_delta[a] = step[a] != 0 ? res / std::abs(dir[a]) : std::numeric_limits<double>::infinity();
  }
  for (;;) {
    int a = 0;
    if (t_max[1] < t_max[a]) a = 1;
    if (t_max[2] < t_max[a]) a = 2;
    const double t_entry = t_max[a];
    if (t_entry > max_range) return std::nullopt;
    v[a] += step[a];
    t_max[a] += t_delta[a];
    if (std::abs(v[a]) >= 32768) return std::nullopt;  // left OctoMap's key range
    const Occupancy o = g.occupancy(v);
    // As state(): the occupied sphere's voxels block like occupied ones.
    if (o == Occupancy::Occupied || (o == Occupancy::Unknown && (unknown_blocks || g.hallucinated(v))))
      return Eigen::Vector3d(origin + std::max(t_entry, 0.0) * dir);
  }
}

}  // namespace augplan::maps_octomap
