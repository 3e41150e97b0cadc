#include "ray_update.hpp"

#include <algorithm>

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

bool KeyMarks::insert(const octomap::OcTreeKey& k) {
  if (const long long f = flat_index(k); f >= 0) {
    std::uint64_t& word = flat_[static_cast<std::size_t>(f >> 6)];
    const std::uint64_t bit = std::uint64_t{1} << (f & 63);
    if (word & bit) return false;
    word |= bit;
    keys_.push_back(k);
    return true;
  }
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

void compute_update(const octomap::OcTree& tree, const octomap::Pointcloud& scan, const octomap::point3d& origin,
                    double maxrange, bool discretize, ScanUpdate& u) {
  u.occupied.clear();
  // The keys every ray can reach: the origin's voxel +- the range (or the points' bounding box
  // when the range is unlimited), one voxel of margin for the rounding of the keys.
  {
    octomap::OcTreeKey lo, hi;
    bool box = false;
    if (maxrange >= 0.0) {
      const double r = maxrange + 2.0 * tree.getResolution();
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
      const float m = static_cast<float>(2.0 * tree.getResolution());
      box = tree.coordToKeyChecked(a - octomap::point3d(m, m, m), lo) && tree.coordToKeyChecked(b + octomap::point3d(m, m, m), hi);
    }
    if (box)
      u.free.begin(lo, hi);
    else
      u.free.begin(octomap::OcTreeKey(1, 1, 1), octomap::OcTreeKey(0, 0, 0));  // hash map only
  }
  auto& [free, occupied, ray, discrete, endpoints] = u;
  const octomap::Pointcloud* points = &scan;
  if (discretize) {
    // computeDiscreteUpdate: one point per endpoint voxel, at its centre, in first-seen order.
    discrete.clear();
    discrete.reserve(scan.size());
    endpoints.clear();
    for (std::size_t i = 0; i < scan.size(); ++i) {
      const octomap::OcTreeKey k = tree.coordToKey(scan[i]);
      if (endpoints.insert(k).second) discrete.push_back(tree.keyToCoord(k));
    }
    points = &discrete;
  }
  for (std::size_t i = 0; i < points->size(); ++i) {
    const octomap::point3d& p = (*points)[i];
    if (maxrange < 0.0 || (p - origin).norm() <= maxrange) {
      if (tree.computeRayKeys(origin, p, ray))
        for (const octomap::OcTreeKey& k : ray) free.insert(k);
      octomap::OcTreeKey key;
      if (tree.coordToKeyChecked(p, key)) occupied.insert(key);
    } else {
      const octomap::point3d direction = (p - origin).normalized();
      const octomap::point3d new_end = origin + direction * static_cast<float>(maxrange);
      if (tree.computeRayKeys(origin, new_end, ray))
        for (const octomap::OcTreeKey& k : ray) free.insert(k);
    }
  }
}

}  // namespace augplan::maps_octomap
