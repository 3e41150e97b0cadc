#include "ray_update.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace augplan::maps_octomap {

std::bitset<512>& KeyMarks::bits_of(const octomap::OcTreeKey& k) {
  const Eigen::Vector3i c(k[0] >> 3, k[1] >> 3, k[2] >> 3);
  if (last_ && c == last_chunk_) return *last_;
  last_chunk_ = c;
  last_ = &bits_[c];  // unordered_map nodes are stable: the pointer stays valid
  return *last_;
}

void KeyMarks::begin(const octomap::OcTreeKey& lo, const octomap::OcTreeKey& hi) {
  clear();
  long long total = 1;
  int n[3];
  for (int a = 0; a < 3; ++a) {
    n[a] = static_cast<int>(hi[a]) - static_cast<int>(lo[a]) + 1;
    total *= std::max(n[a], 0);
  }
  if (total <= 0 || total > kMaxFlatBits) {
    n_[0] = n_[1] = n_[2] = 0;
    return;
  }
  for (int a = 0; a < 3; ++a) {
    lo_[a] = lo[a];
    n_[a] = n[a];
  }
  const auto words = static_cast<std::size_t>((total + 63) / 64);
  if (flat_.size() < words) flat_.resize(words, 0);  // cleared bits stay cleared between scans
}

bool KeyMarks::contains_hashed(const octomap::OcTreeKey& k) const {
  const auto it = bits_.find(Eigen::Vector3i(k[0] >> 3, k[1] >> 3, k[2] >> 3));
  return it != bits_.end() && it->second.test(DistanceChunk::local_index(k[0] & 7, k[1] & 7, k[2] & 7));
}

octomap::OcTreeKey KeyMarks::box_lo() const {
  if (n_[0] == 0) return octomap::OcTreeKey(1, 1, 1);
  return octomap::OcTreeKey(static_cast<octomap::key_type>(lo_[0]), static_cast<octomap::key_type>(lo_[1]),
                            static_cast<octomap::key_type>(lo_[2]));
}

octomap::OcTreeKey KeyMarks::box_hi() const {
  if (n_[0] == 0) return octomap::OcTreeKey(0, 0, 0);
  return octomap::OcTreeKey(static_cast<octomap::key_type>(lo_[0] + n_[0] - 1),
                            static_cast<octomap::key_type>(lo_[1] + n_[1] - 1),
                            static_cast<octomap::key_type>(lo_[2] + n_[2] - 1));
}

bool KeyMarks::insert_hashed(const octomap::OcTreeKey& k) {
  std::bitset<512>& b = bits_of(k);
  const int i = DistanceChunk::local_index(k[0] & 7, k[1] & 7, k[2] & 7);
  if (b.test(i)) return false;
  b.set(i);
  keys_.push_back(k);
  return true;
}

void KeyMarks::clear() {
  for (const octomap::OcTreeKey& k : keys_) {
    if (const long long f = flat_index(k); f >= 0)
      flat_[static_cast<std::size_t>(f >> 6)] &= ~(std::uint64_t{1} << (f & 63));
    else
      bits_of(k).reset(DistanceChunk::local_index(k[0] & 7, k[1] & 7, k[2] & 7));
  }
  keys_.clear();
}

namespace {

/// The voxels a ray from `origin` to `end` crosses before the one holding `end`, marked in
/// `marks`: the 3D DDA of Amanatides & Woo ("A fast voxel traversal algorithm for ray tracing",
/// Eurographics 1987) with OcTreeBaseImpl::computeRayKeys' arithmetic in OctoMap 1.9.7 (float
/// direction and length, double parameters along the ray), so that the keys are the same, but
/// without the intermediate KeyRay. False (nothing marked) when either end is outside the tree.
bool mark_ray(const octomap::OcTree& tree, const octomap::point3d& origin, const octomap::point3d& end, KeyMarks& marks) {
  octomap::OcTreeKey key, key_end;
  if (!tree.coordToKeyChecked(origin, key) || !tree.coordToKeyChecked(end, key_end)) return false;
  if (key == key_end) return true;
  marks.insert(key);
  octomap::point3d direction = end - origin;
  const float length = static_cast<float>(direction.norm());
  direction /= length;
  const double res = tree.getResolution();
  int step[3];
  double t_max[3], t_delta[3];
  for (int a = 0; a < 3; ++a) {
    step[a] = direction(a) > 0.0 ? 1 : (direction(a) < 0.0 ? -1 : 0);
    if (step[a] != 0) {
      double border = tree.keyToCoord(key[a]);  // the voxel's face the ray leaves through
      border += static_cast<float>(step[a] * res * 0.5);
      t_max[a] = (border - origin(a)) / direction(a);
      t_delta[a] = res / std::fabs(direction(a));
    } else {
      t_max[a] = t_delta[a] = std::numeric_limits<double>::max();
    }
  }
  const auto next_axis = [&] {
    return t_max[0] < t_max[1] ? (t_max[0] < t_max[2] ? 0 : 2) : (t_max[1] < t_max[2] ? 1 : 2);
  };
  // Rounding can step past the end's voxel: the walk also stops where the ray is longer than the
  // segment. It never leaves the box of the two end voxels by more than that one step.
  const long long f_start = marks.inner_index(key, 2), f_end = marks.inner_index(key_end, 2);
  if (f_start >= 0 && f_end >= 0) {
    // Both ends well inside the flat bits: follow the bit index along (one compare per step).
    // The parameters in registers rather than indexed arrays: the walk is one dependency chain.
    const long long df0 = step[0], df1 = step[1] * marks.stride(1), df2 = step[2] * marks.stride(2);
    double t0 = t_max[0], t1 = t_max[1], t2 = t_max[2];
    const double d0 = t_delta[0], d1 = t_delta[1], d2 = t_delta[2];
    for (long long f = f_start;;) {
      if (t0 < t1 && t0 < t2) {  // next_axis(), written out
        key[0] = static_cast<octomap::key_type>(key[0] + step[0]);
        f += df0;
        t0 += d0;
      } else if (!(t0 < t1) && t1 < t2) {
        key[1] = static_cast<octomap::key_type>(key[1] + step[1]);
        f += df1;
        t1 += d1;
      } else {
        key[2] = static_cast<octomap::key_type>(key[2] + step[2]);
        f += df2;
        t2 += d2;
      }
      if (f == f_end) return true;
      if (std::min(std::min(t0, t1), t2) > length) return true;
      marks.insert_at(f, key);
    }
  }
  for (;;) {
    const int a = next_axis();
    key[a] = static_cast<octomap::key_type>(key[a] + step[a]);
    t_max[a] += t_delta[a];
    if (key == key_end) return true;
    if (std::min(std::min(t_max[0], t_max[1]), t_max[2]) > length) return true;
    marks.insert(key);
  }
}

}  // namespace

void compute_update(const octomap::OcTree& tree, const octomap::Pointcloud& scan, const octomap::point3d& origin,
                    double maxrange, bool discretize, ScanUpdate& u, const std::vector<float>* hit_weights) {
  u.occupied.clear();
  u.hit_weight.clear();
  // The keys every ray can reach: the origin's voxel +- the range (or the points' bounding box
  // when the range is unlimited), with a margin of voxels for the rounding of the keys and for
  // mark_ray's walk in the flat bits.
  {
    octomap::OcTreeKey lo, hi;
    bool box = false;
    if (maxrange >= 0.0) {
      const double r = maxrange + 4.0 * tree.getResolution();
      const octomap::point3d a(origin.x() - r, origin.y() - r, origin.z() - r);
      const octomap::point3d b(origin.x() + r, origin.y() + r, origin.z() + r);
      box = tree.coordToKeyChecked(a, lo) && tree.coordToKeyChecked(b, hi);
    } else if (scan.size() > 0) {
      octomap::point3d a = origin, b = origin;
      for (std::size_t i = 0; i < scan.size(); ++i)
        for (int k = 0; k < 3; ++k) {
          a(k) = std::min(a(k), scan[i](k));
          b(k) = std::max(b(k), scan[i](k));
        }
      const float m = static_cast<float>(4.0 * tree.getResolution());
      box = tree.coordToKeyChecked(a - octomap::point3d(m, m, m), lo) && tree.coordToKeyChecked(b + octomap::point3d(m, m, m), hi);
    }
    if (box)
      u.free.begin(lo, hi);
    else
      u.free.begin(octomap::OcTreeKey(1, 1, 1), octomap::OcTreeKey(0, 0, 0));  // hash map only
  }
  u.hits.begin(u.free.box_lo(), u.free.box_hi());
  KeyMarks& free = u.free;
  octomap::KeySet& occupied = u.occupied;
  const octomap::Pointcloud* points = &scan;
  if (discretize) {
    // computeDiscreteUpdate: one point per endpoint voxel, at its centre, in first-seen order
    // (with weights: the voxel's hit weight is the largest of its points').
    u.discrete.clear();
    u.discrete.reserve(scan.size());
    u.endpoints.begin(free.box_lo(), free.box_hi());
    for (std::size_t i = 0; i < scan.size(); ++i) {
      const octomap::OcTreeKey k = tree.coordToKey(scan[i]);
      if (u.endpoints.insert(k)) u.discrete.push_back(tree.keyToCoord(k));
      if (hit_weights) {
        const auto [it, added] = u.hit_weight.emplace(k, (*hit_weights)[i]);
        if (!added) it->second = std::max(it->second, (*hit_weights)[i]);
      }
    }
    points = &u.discrete;
  }
  for (std::size_t i = 0; i < points->size(); ++i) {
    const octomap::point3d& p = (*points)[i];
    if (maxrange < 0.0 || (p - origin).norm() <= maxrange) {
      mark_ray(tree, origin, p, free);
      octomap::OcTreeKey key;
      if (!tree.coordToKeyChecked(p, key)) continue;
      if (hit_weights) {
        // Discretized: the voxel's weight, set above; else this point's.
        const float w = discretize ? u.hit_weight.at(key) : (*hit_weights)[i];
        if (!(w >= kMinHitWeight)) continue;  // no hit: the ray only clears
        if (!discretize) {
          const auto [it, added] = u.hit_weight.emplace(key, w);
          if (!added) it->second = std::max(it->second, w);
        }
      }
      occupied.insert(key);
      u.hits.insert(key);
    } else {
      const octomap::point3d direction = (p - origin).normalized();
      const octomap::point3d new_end = origin + direction * static_cast<float>(maxrange);
      mark_ray(tree, origin, new_end, free);
    }
  }
}

}  // namespace augplan::maps_octomap
