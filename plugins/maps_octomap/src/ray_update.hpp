// augplan maps_octomap — the key sets of one OctoMap scan update, without a hash-set node per
// free voxel.
#pragma once

#include <octomap/OcTree.h>

#include <bitset>
#include <unordered_map>
#include <vector>

#include "augplan/maps_octomap/distance_field.hpp"

namespace augplan::maps_octomap {

/// A set of OctoMap keys for one scan: one bit per voxel in 8^3 chunks of bits kept between
/// scans, and the keys in first-seen order. Inserting costs a bit test (the chunk of the last key
/// is remembered: consecutive keys of a ray mostly share it); clear() resets the bits it set.
class KeyMarks {
 public:
  /// True when k was not in the set yet.
  bool insert(const octomap::OcTreeKey& k);
  void clear();
  const std::vector<octomap::OcTreeKey>& keys() const { return keys_; }

 private:
  std::bitset<512>& bits_of(const octomap::OcTreeKey& k);
  std::unordered_map<Eigen::Vector3i, std::bitset<512>, ChunkIndexHash> bits_;
  Eigen::Vector3i last_chunk_{-1, -1, -1};
  std::bitset<512>* last_ = nullptr;
  std::vector<octomap::OcTreeKey> keys_;
};

/// The key sets of one scan and the buffers that compute them (reused between scans).
struct ScanUpdate {
  KeyMarks free;              // still holds the occupied keys: skip those (occupied wins)
  octomap::KeySet occupied;
  octomap::KeyRay ray;
  octomap::Pointcloud discrete;
  octomap::KeySet endpoints;
};

/// OccupancyOcTreeBase::computeDiscreteUpdate / computeUpdate of OctoMap 1.9.7 (no bounding box),
/// step for step and with the same float arithmetic, into `u` (cleared first): rays from
/// `origin` to every point (to its voxel centre, one per endpoint voxel, when `discretize`) mark
/// the voxels they cross free; endpoints within `maxrange` (< 0: unlimited) are occupied, longer
/// rays clear up to `maxrange`. OctoMap then erases the occupied keys from the free set; here the
/// caller skips them.
void compute_update(const octomap::OcTree& tree, const octomap::Pointcloud& scan, const octomap::point3d& origin,
                    double maxrange, bool discretize, ScanUpdate& u);

}  // namespace augplan::maps_octomap
