#include "augplan/maps_octomap/octomap_mapper.hpp"

#include <octomap/OcTree.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "augplan/maps_octomap/depth_cloud.hpp"
#include "augplan/maps_octomap/incremental_edt.hpp"
#include "ray_update.hpp"

namespace augplan::maps_octomap {

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

octomap::point3d to_octo(const Eigen::Vector3d& p) {
  return {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())};
}

/// Voxels compute_distance_field allocates at most (11 bytes each: about 0.5 GB).
constexpr double kMaxFieldVoxels = 5.0e7;

VoxelIndex voxel_of(const octomap::OcTreeKey& k) {
  return {static_cast<int>(k[0]) - 32768, static_cast<int>(k[1]) - 32768, static_cast<int>(k[2]) - 32768};
}

Occupancy occupancy_of(const octomap::OcTree& tree, const octomap::OcTreeNode* node) {
  if (!node) return Occupancy::Unknown;
  return tree.isNodeOccupied(node) ? Occupancy::Occupied : Occupancy::Free;
}

}  // namespace

void OctomapParams::validate() const {
  auto bad = [](const std::string& what) { throw std::invalid_argument(what); };
  if (!(resolution > 0)) bad("resolution must be positive");
  if (!(prob_hit > 0.5 && prob_hit < 1.0)) bad("prob_hit must be in (0.5, 1)");
  if (!(prob_miss > 0.0 && prob_miss < 0.5)) bad("prob_miss must be in (0, 0.5)");
  if (!(clamping_min > 0.0 && clamping_min < occupancy_threshold))
    bad("clamping_min must be in (0, occupancy_threshold)");
  if (!(clamping_max > occupancy_threshold && clamping_max < 1.0))
    bad("clamping_max must be in (occupancy_threshold, 1)");
  if (edt && !(max_distance > 0)) bad("max_distance must be positive");
  if (edt_box && edt_box->isEmpty()) bad("edt box is empty (min must be below max)");
  if (edt && !(max_distance / resolution <= 1000.0)) bad("max_distance must be at most 1000 voxels (resolution)");
  if (!(clear_sphere_radius >= 0)) bad("clear sphere radius must not be negative");
  if (!(occupied_sphere_radius >= 0)) bad("occupied sphere radius must not be negative");
  if (occupied_sphere_radius > 0 && !edt) bad("the occupied sphere needs the distance field (edt)");
}

float OctomapParams::assumed_free_logodds() const {
  const double lo = octomap::logodds(clamping_min), thr = octomap::logodds(occupancy_threshold);
  return static_cast<float>(0.5 * (lo + thr) + 1.234567e-4);
}

struct OctomapMapper::Impl {
  Impl(double res, double max_distance, bool unknown_is_occupied, bool through_unknown)
      : tree(res), edt(res, max_distance, unknown_is_occupied, through_unknown) {}
  octomap::OcTree tree;
  octomap::Pointcloud cloud;  // reused between frames
  ScanUpdate scan;
  IncrementalEdt edt;
  std::shared_ptr<const DistanceField> field;  // view of the current EDT state (null: changed)
};

OctomapMapper::OctomapMapper(const OctomapParams& params) : params_(params) {
  params_.validate();
  // Without the field the EDT object stays empty (a one-voxel clamp, valid at any resolution).
  impl_ = std::make_unique<Impl>(params_.resolution, params_.edt ? params_.max_distance : params_.resolution,
                                 params_.unknown_is_occupied, params_.distance_through_unknown);
  auto& t = impl_->tree;
  t.setProbHit(params_.prob_hit);
  t.setProbMiss(params_.prob_miss);
  t.setClampingThresMin(params_.clamping_min);
  t.setClampingThresMax(params_.clamping_max);
  t.setOccupancyThres(params_.occupancy_threshold);
  clamp_min_logodds_ = t.getClampingThresMinLog();
  clamp_max_logodds_ = t.getClampingThresMaxLog();
}

OctomapMapper::~OctomapMapper() = default;

const octomap::OcTree& OctomapMapper::tree() const {
  if (params_.lazy_eval) impl_->tree.updateInnerOccupancy();
  return impl_->tree;
}
std::shared_ptr<octomap::OcTree> OctomapMapper::observed_tree() const {
  if (params_.lazy_eval) impl_->tree.updateInnerOccupancy();  // inner nodes for the copy and the file
  const auto& tree = impl_->tree;
  if (!(params_.clear_sphere_radius > 0)) {
    auto copy = std::make_shared<octomap::OcTree>(tree);
    copy->enableChangeDetection(false);
    return copy;
  }
  // Rebuilt leaf by leaf rather than copied and pruned with deleteNode: OctoMap's deleteNode
  // leaves an empty child array behind when it removes a node's last child.
  auto out = std::make_shared<octomap::OcTree>(params_.resolution);
  out->setProbHit(params_.prob_hit);
  out->setProbMiss(params_.prob_miss);
  out->setClampingThresMin(params_.clamping_min);
  out->setClampingThresMax(params_.clamping_max);
  out->setOccupancyThres(params_.occupancy_threshold);
  const float tag = params_.assumed_free_logodds();
  const unsigned depth_max = tree.getTreeDepth();
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const float v = it->getLogOdds();
    if (v == tag) continue;
    const octomap::OcTreeKey k = it.getIndexKey();  // the lowest key of a pruned leaf's voxels
    const int n = 1 << (depth_max - it.getDepth());  // voxels per axis
    const int lo[3] = {k[0], k[1], k[2]};
    for (int dz = 0; dz < n; ++dz)
      for (int dy = 0; dy < n; ++dy)
        for (int dx = 0; dx < n; ++dx)
          out->setNodeValue(octomap::OcTreeKey(static_cast<octomap::key_type>(lo[0] + dx),
                                               static_cast<octomap::key_type>(lo[1] + dy),
                                               static_cast<octomap::key_type>(lo[2] + dz)),
                            v, true);
  }
  out->updateInnerOccupancy();
  out->prune();
  return out;
}

std::size_t OctomapMapper::num_nodes() const { return impl_->tree.size(); }

double OctomapMapper::memory_mb() const {
  return static_cast<double>(impl_->tree.memoryUsage()) / (1024.0 * 1024.0) + impl_->edt.memory_mb();
}

IntegrationStats OctomapMapper::integrate_points(const std::vector<Eigen::Vector3f>& points,
                                                 const Eigen::Vector3d& origin,
                                                 const std::vector<float>* hit_weights) {
  if (hit_weights && hit_weights->size() != points.size())
    throw std::invalid_argument("hit weights: " + std::to_string(hit_weights->size()) + " for " +
                                std::to_string(points.size()) + " points");
  IntegrationStats st;
  st.points = points.size();
  auto& cloud = impl_->cloud;
  cloud.clear();
  cloud.reserve(points.size());
  const double r = params_.max_range;
  Eigen::AlignedBox3d seen;
  seen.extend(origin);
  for (const auto& p : points) {
    cloud.push_back(p.x(), p.y(), p.z());
    // What insertPointCloud touches: the segment origin..endpoint, clipped at max_range.
    Eigen::Vector3d q = p.cast<double>();
    const double len = (q - origin).norm();
    if (r > 0 && len > r) q = origin + (q - origin) * (r / len);
    seen.extend(q);
  }
  const auto t0 = Clock::now();
  // insertPointCloud's own steps (OccupancyOcTreeBase::insertPointCloud: the key sets of one
  // update, then the misses, then the hits), so that every voxel it changes reaches the distance
  // field, with the free cells marked in bit chunks rather than a hash set (compute_update), and
  // with a miss (a hit) skipped where the field knows the voxel's log-odds sit at the lower
  // (upper) clamp - where OcTree::updateNode would return unchanged after a descent of the tree.
  auto& tree = impl_->tree;
  ScanUpdate& u = impl_->scan;
  compute_update(tree, cloud, to_octo(origin), r > 0 ? r : -1.0, params_.discretize, u, hit_weights);
  const KeyMarks& free_cells = u.free;
  const octomap::KeySet& occupied_cells = u.occupied;
  const bool mirror = params_.edt;
  for (const octomap::OcTreeKey& k : free_cells.keys()) {
    if (u.hits.contains(k)) continue;  // occupied wins (computeUpdate erases it from the free set)
    if (mirror && (impl_->edt.flags(voxel_of(k)) & DistanceChunk::kSaturatedFree)) {
      ++st.misses_skipped;
      continue;
    }
    const octomap::OcTreeNode* node = tree.updateNode(k, false, params_.lazy_eval);
    if (mirror) note(k, node);
  }
  for (const octomap::OcTreeKey& k : occupied_cells) {
    if (mirror && (impl_->edt.flags(voxel_of(k)) & DistanceChunk::kSaturatedOccupied)) {
      ++st.hits_skipped;  // at the upper clamp: updateNode would return it unchanged
      continue;
    }
    const float w = hit_weights ? u.hit_weight.at(k) : 1.0f;
    const octomap::OcTreeNode* node = w >= 1.0f ? tree.updateNode(k, true, params_.lazy_eval)
                                                : tree.updateNode(k, w * tree.getProbHitLog(), params_.lazy_eval);
    if (mirror) note(k, node);
  }
  st.insert_ms = ms_since(t0);
  // Widen to whole voxels.
  const double res = params_.resolution;
  const Eigen::Vector3d lo = (seen.min() / res).array().floor() * res;
  const Eigen::Vector3d hi = ((seen.max() / res).array().floor() + 1.0) * res;
  observed_.extend(Eigen::AlignedBox3d(lo, hi));
  edt_stale_ = params_.edt;
  impl_->field.reset();
  return st;
}

IntegrationStats OctomapMapper::integrate_depth(const Image<float>& depth, const CameraInfo& info,
                                                const Eigen::Isometry3d& T_world_camera) {
  return integrate_points(depth_to_world_points(depth, info, T_world_camera), T_world_camera.translation());
}

IntegrationStats OctomapMapper::integrate_cloud(const PointCloud& cloud) {
  std::vector<Eigen::Vector3f> pts;
  pts.reserve(cloud.points.size());
  const Eigen::Isometry3f T = cloud.T_world_sensor.cast<float>();
  for (const auto& p : cloud.points)
    if (p.allFinite()) pts.push_back(T * p);
  return integrate_points(pts, cloud.T_world_sensor.translation());
}

std::size_t OctomapMapper::apply_clear_sphere(const Eigen::Vector3d& c) {
  const double r = params_.clear_sphere_radius, res = params_.resolution;
  if (!(r > 0) || !c.allFinite()) return 0;
  if (last_sphere_centre_ && (c - *last_sphere_centre_).norm() < 0.5 * res) return 0;
  last_sphere_centre_ = c;
  auto& tree = impl_->tree;
  const float tag = params_.assumed_free_logodds();
  const int n = static_cast<int>(std::ceil(r / res)) + 1;
  octomap::OcTreeKey k0;
  if (!tree.coordToKeyChecked(to_octo(c), k0)) return 0;
  std::size_t marked = 0;
  const double r2 = r * r;
  for (int dz = -n; dz <= n; ++dz)
    for (int dy = -n; dy <= n; ++dy)
      for (int dx = -n; dx <= n; ++dx) {
        const int kx = k0[0] + dx, ky = k0[1] + dy, kz = k0[2] + dz;
        if (kx < 0 || ky < 0 || kz < 0 || kx > 65535 || ky > 65535 || kz > 65535) continue;
        const octomap::OcTreeKey key(static_cast<octomap::key_type>(kx), static_cast<octomap::key_type>(ky),
                                     static_cast<octomap::key_type>(kz));
        const octomap::point3d q = tree.keyToCoord(key);
        const double ex = q.x() - c.x(), ey = q.y() - c.y(), ez = q.z() - c.z();
        if (ex * ex + ey * ey + ez * ez > r2) continue;
        if (params_.edt) {
          // The field mirrors the tree: a voxel with a node there has a known state here.
          const std::uint8_t f = impl_->edt.flags(voxel_of(key));
          if ((f & DistanceChunk::kStateMask) != static_cast<std::uint8_t>(Occupancy::Unknown)) continue;
          // A hallucinated obstacle stays one until observed (as map.tsdf's).
          if (f & DistanceChunk::kHallucinated) continue;
        } else if (tree.search(key) != nullptr) {
          continue;  // observed (or already assumed)
        }
        const octomap::OcTreeNode* node = tree.setNodeValue(key, tag, params_.lazy_eval);
        if (params_.edt) note(key, node);
        ++marked;
      }
  if (marked > 0) {
    const Eigen::Vector3d lo = ((c.array() - r) / res).floor() * res, hi = (((c.array() + r) / res).floor() + 1.0) * res;
    observed_.extend(Eigen::AlignedBox3d(lo, hi));  // allocated: the distance-field box must hold it
    edt_stale_ = params_.edt;
    impl_->field.reset();
  }
  return marked;
}

void OctomapMapper::note(const octomap::OcTreeKey& key, const octomap::OcTreeNode* node) {
  const float v = node->getLogOdds();
  const std::optional<float> tag = assumed_tag();
  impl_->edt.set(voxel_of(key), occupancy_of(impl_->tree, node), tag && v == *tag, v <= clamp_min_logodds_,
                 v >= clamp_max_logodds_);
}

std::size_t OctomapMapper::apply_occupied_sphere(const Eigen::Vector3d& c) {
  const double r = params_.occupied_sphere_radius, res = params_.resolution;
  if (!(r > 0) || !c.allFinite()) return 0;
  if (last_occupied_centre_ && (c - *last_occupied_centre_).norm() < 0.5 * res) return 0;
  last_occupied_centre_ = c;
  const std::size_t marked = impl_->edt.hallucinate(c, r);
  if (marked > 0) {
    const Eigen::Vector3d lo = ((c.array() - r) / res).floor() * res, hi = (((c.array() + r) / res).floor() + 1.0) * res;
    observed_.extend(Eigen::AlignedBox3d(lo, hi));
    edt_stale_ = true;
    impl_->field.reset();
  }
  return marked;
}

double OctomapMapper::update_edt() {
  if (!params_.edt) return 0.0;
  const auto t0 = Clock::now();
  auto& im = *impl_;
  im.edt.update();
  im.field.reset();
  edt_stale_ = false;
  return ms_since(t0);
}

std::optional<float> OctomapMapper::assumed_tag() const {
  return params_.clear_sphere_radius > 0 ? std::optional<float>(params_.assumed_free_logodds()) : std::nullopt;
}

std::shared_ptr<const OctomapSnapshot> OctomapMapper::snapshot() {
  auto& im = *impl_;
  if (edt_stale_) update_edt();
  if (params_.edt) {
    // The field mirrors every voxel's state: the snapshot needs no copy of the tree.
    if (!im.field) im.field = im.edt.field(params_.edt_box);
    return std::make_shared<const OctomapSnapshot>(nullptr, im.field, observed_, assumed_tag());
  }
  if (params_.lazy_eval) im.tree.updateInnerOccupancy();
  auto copy = std::make_shared<octomap::OcTree>(im.tree);  // deep copy (OcTreeBaseImpl copy ctor)
  return std::make_shared<const OctomapSnapshot>(std::move(copy), nullptr, observed_, assumed_tag());
}

std::shared_ptr<const DistanceField> compute_distance_field(const octomap::OcTree& tree, double max_distance,
                                                            bool unknown_is_occupied,
                                                            const std::optional<Eigen::AlignedBox3d>& box) {
  IncrementalEdt edt(tree.getResolution(), max_distance, unknown_is_occupied);
  const unsigned depth_max = tree.getTreeDepth();
  // Pruned leaves stand for n^3 voxels each: count them before allocating anything (a leaf near
  // the root of a malformed file stands for trillions).
  double voxels = 0.0;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
    voxels += std::pow(8.0, static_cast<double>(depth_max - it.getDepth()));
  if (!(voxels <= kMaxFieldVoxels)) {
    char count[32];
    std::snprintf(count, sizeof count, "%.3g", voxels);
    throw std::invalid_argument(std::string("distance field of ") + count + " voxels is too large (limit " +
                                std::to_string(static_cast<long>(kMaxFieldVoxels)) +
                                "); the tree's leaves cover too much space at its resolution");
  }
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const Occupancy state = occupancy_of(tree, &*it);
    const VoxelIndex lo = voxel_of(it.getIndexKey());  // the lowest voxel of a pruned leaf
    const int n = 1 << (depth_max - it.getDepth());   // voxels per axis
    for (int dz = 0; dz < n; ++dz)
      for (int dy = 0; dy < n; ++dy)
        for (int dx = 0; dx < n; ++dx) edt.set(lo + VoxelIndex(dx, dy, dz), state);
  }
  edt.update();
  return edt.field(box);
}

}  // namespace augplan::maps_octomap
