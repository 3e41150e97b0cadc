// augplan maps_octomap — the key sets of one OctoMap scan update, without a hash-set node per
// free voxel.
#pragma once

#include <octomap/OcTree.h>

#include <bitset>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "augplan/maps_octomap/distance_field.hpp"

namespace augplan::maps_octomap {

/// A set of OctoMap keys for one scan: one bit per voxel, and the keys in first-seen order.
/// Inside the box given to begin() (the scan's reach) the bits are one flat array, so that an
/// insert is an index computation and a bit test; a key outside it (never, for a box that holds
/// every ray) falls back to 8^3 chunks of bits in a hash map. clear() resets the bits it set.
class KeyMarks {
 public:
  /// Prepares the flat bits for keys in [lo, hi] (inclusive; left to the hash map when that box
  /// holds more than kMaxFlatBits voxels) and clears the set.
  void begin(const octomap::OcTreeKey& lo, const octomap::OcTreeKey& hi);
  /// True when k was not in the set yet.
  bool insert(const octomap::OcTreeKey& k) {
    const long long f = flat_index(k);
    return f < 0 ? insert_hashed(k) : insert_at(f, k);
  }
  bool contains(const octomap::OcTreeKey& k) const {
    const long long f = flat_index(k);
    if (f < 0) return contains_hashed(k);
    return (flat_[static_cast<std::size_t>(f >> 6)] >> (f & 63)) & 1u;
  }
  void clear();
  const std::vector<octomap::OcTreeKey>& keys() const { return keys_; }

  /// For walking a ray in the flat bits: the bit index of k when k lies in the flat box at least
  /// `margin` voxels inside its faces (else -1), the index step per axis, and insert() by index
  /// (f must be the index of k).
  long long inner_index(const octomap::OcTreeKey& k, int margin) const {
    for (int a = 0; a < 3; ++a)
      if (k[a] - lo_[a] < margin || lo_[a] + n_[a] - 1 - k[a] < margin) return -1;
    return flat_index(k);
  }
  long long stride(int axis) const { return axis == 0 ? 1 : axis == 1 ? n_[0] : static_cast<long long>(n_[0]) * n_[1]; }
  bool insert_at(long long f, const octomap::OcTreeKey& k) {
    std::uint64_t& word = flat_[static_cast<std::size_t>(f >> 6)];
    const std::uint64_t bit = std::uint64_t{1} << (f & 63);
    if (word & bit) return false;
    word |= bit;
    keys_.push_back(k);
    return true;
  }
  /// The box of the flat bits (empty, lo above hi, when there are none).
  octomap::OcTreeKey box_lo() const;
  octomap::OcTreeKey box_hi() const;

  static constexpr long long kMaxFlatBits = 1LL << 26;  // 8 MB of bits

 private:
  /// Index of k's bit in the flat array, or -1 outside its box.
  long long flat_index(const octomap::OcTreeKey& k) const {
    const int u = k[0] - lo_[0], v = k[1] - lo_[1], w = k[2] - lo_[2];
    if (u < 0 || v < 0 || w < 0 || u >= n_[0] || v >= n_[1] || w >= n_[2]) return -1;
    return (static_cast<long long>(w) * n_[1] + v) * n_[0] + u;
  }
  bool insert_hashed(const octomap::OcTreeKey& k);
  bool contains_hashed(const octomap::OcTreeKey& k) const;
  std::bitset<512>& bits_of(const octomap::OcTreeKey& k);
  int lo_[3] = {0, 0, 0}, n_[3] = {0, 0, 0};  // the flat box (n_ = 0: none)
  std::vector<std::uint64_t> flat_;
  std::unordered_map<Eigen::Vector3i, std::bitset<512>, ChunkIndexHash> bits_;
  Eigen::Vector3i last_chunk_{-1, -1, -1};
  std::bitset<512>* last_ = nullptr;
  std::vector<octomap::OcTreeKey> keys_;
};

/// The key sets of one scan and the buffers that compute them (reused between scans).
struct ScanUpdate {
  KeyMarks free;              // still holds the occupied keys: skip those (occupied wins)
  octomap::KeySet occupied;   // in OctoMap's order (the order of the updates)
  KeyMarks hits;              // the same keys, for membership tests
  octomap::Pointcloud discrete;
  KeyMarks endpoints;         // the endpoint voxels seen, when discretizing
  /// With hit weights: the weight of each occupied key (the largest of its points').
  std::unordered_map<octomap::OcTreeKey, float, octomap::OcTreeKey::KeyHash> hit_weight;
};

/// OccupancyOcTreeBase::computeDiscreteUpdate / computeUpdate of OctoMap 1.9.7 (no bounding box),
/// step for step and with the same float arithmetic, into `u` (cleared first): rays from
/// `origin` to every point (to its voxel centre, one per endpoint voxel, when `discretize`) mark
/// the voxels they cross free; endpoints within `maxrange` (< 0: unlimited) are occupied, longer
/// rays clear up to `maxrange`. OctoMap then erases the occupied keys from the free set; here the
/// caller skips them. With `hit_weights` (one per point, in [0, 1]): an endpoint voxel takes the
/// largest weight of its points (u.hit_weight), and one whose weight is below kMinHitWeight is
/// no hit (its rays still clear space).
void compute_update(const octomap::OcTree& tree, const octomap::Pointcloud& scan, const octomap::point3d& origin,
                    double maxrange, bool discretize, ScanUpdate& u, const std::vector<float>* hit_weights = nullptr);

constexpr float kMinHitWeight = 1e-3f;

}  // namespace augplan::maps_octomap
