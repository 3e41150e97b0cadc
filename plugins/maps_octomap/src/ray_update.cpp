#include "ray_update.hpp"

namespace augplan::maps_octomap {

std::bitset<512>& KeyMarks::bits_of(const octomap::OcTreeKey& k) {
  const Eigen::Vector3i c(k[0] >> 3, k[1] >> 3, k[2] >> 3);
  if (last_ && c == last_chunk_) return *last_;
  last_chunk_ = c;
  last_ = &bits_[c];  // unordered_map nodes are stable: the pointer stays valid
  return *last_;
}

bool KeyMarks::insert(const octomap::OcTreeKey& k) {
  std::bitset<512>& b = bits_of(k);
  const int i = DistanceChunk::local_index(k[0] & 7, k[1] & 7, k[2] & 7);
  if (b.test(i)) return false;
  b.set(i);
  keys_.push_back(k);
  return true;
}

void KeyMarks::clear() {
  for (const octomap::OcTreeKey& k : keys_) bits_of(k).reset(DistanceChunk::local_index(k[0] & 7, k[1] & 7, k[2] & 7));
  keys_.clear();
}

void compute_update(const octomap::OcTree& tree, const octomap::Pointcloud& scan, const octomap::point3d& origin,
                    double maxrange, bool discretize, ScanUpdate& u) {
  u.free.clear();
  u.occupied.clear();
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
