// augplan maps — private state of TsdfEsdfMapper (shared by the TSDF and ESDF sources).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <unordered_map>
#include <vector>

#include "augplan/maps/tsdf_esdf_mapper.hpp"

namespace augplan::maps {

struct EsdfSlot;

/// Copy-on-write holder of one block: `writable` is cleared when a snapshot takes the block;
/// the next write then copies it if the snapshot still holds it.
template <typename B>
struct CowBlock {
  std::shared_ptr<B> data = std::make_shared<B>();
  bool writable = true;
  B& write() {
    if (!writable) {
      if (data.use_count() > 1) data = std::make_shared<B>(*data);
      writable = true;
    }
    return *data;
  }
  const B& read() const { return *data; }
};

struct TsdfSlot {
  BlockIndex index;
  CowBlock<TsdfBlock> block;
  bool dirty = false;  // changed since the last ESDF update
  EsdfSlot* esdf = nullptr;
};

struct EsdfSlot {
  BlockIndex index;
  CowBlock<EsdfBlock> block;
  EsdfSlot* nbr[27] = {};  // neighbour blocks by direction code; nbr[13] = this
  TsdfSlot* tsdf = nullptr;
  int unknown = kVoxelsPerBlock;  // voxels without a distance (for the robot spheres)
  // The lower queue's bucket each voxel waits in, kNotQueued if none (working state, not in
  // snapshots).
  static constexpr std::uint16_t kNotQueued = 0xffff;
  std::array<std::uint16_t, kVoxelsPerBlock> queued_bucket = not_queued();

 private:
  static constexpr std::array<std::uint16_t, kVoxelsPerBlock> not_queued() {
    std::array<std::uint16_t, kVoxelsPerBlock> a{};
    a.fill(kNotQueued);
    return a;
  }
};

/// Direction code of an offset in {-1, 0, 1}^3.
constexpr int dir_code(int dx, int dy, int dz) { return (dx + 1) + 3 * (dy + 1) + 9 * (dz + 1); }
constexpr int kSelfDir = 13;
constexpr int opposite_dir(int code) { return 26 - code; }

/// Neighbour of local voxel i in direction k: block direction code and local index there.
struct NeighbourTable {
  std::uint8_t block[kVoxelsPerBlock][27];
  std::uint16_t local[kVoxelsPerBlock][27];
  float step[27];  // |offset| in voxels
  NeighbourTable();
  static const NeighbourTable& get();
};

/// Bucketed priority queue of (slot, voxel) keyed by |distance| (voxblox's BucketQueue idea):
/// pops come in approximately increasing distance, which keeps re-expansions rare. A voxel is
/// pushed again when its key falls into an earlier bucket; the stale entry is skipped on pop.
class BucketQueue {
 public:
  struct Entry {
    EsdfSlot* slot;
    std::uint16_t voxel;
  };
  void reset(double bucket_width, double max_key);
  /// The bucket a key falls in (clamped to the last).
  std::uint16_t bucket_of(float key) const {
    const std::size_t b = static_cast<std::size_t>(std::fabs(key) * inv_width_);
    return static_cast<std::uint16_t>(std::min(b, buckets_.size() - 1));
  }
  void push(EsdfSlot* s, int voxel, std::uint16_t bucket);
  /// Pops from the lowest non-empty bucket; *bucket is the one popped from.
  bool pop(Entry* e, std::uint16_t* bucket);
  bool empty() const { return size_ == 0; }

 private:
  std::vector<std::vector<Entry>> buckets_;
  double inv_width_ = 1.0;
  std::size_t current_ = 0;
  std::size_t size_ = 0;
};

struct TsdfEsdfMapper::Impl {
  explicit Impl(const MapperConfig& c) : cfg(c) {}
  MapperConfig cfg;
  std::unordered_map<BlockIndex, std::unique_ptr<TsdfSlot>, BlockIndexHash> tsdf;
  std::unordered_map<BlockIndex, std::unique_ptr<EsdfSlot>, BlockIndexHash> esdf;
  std::vector<TsdfSlot*> dirty;
  bool has_color = false;

  // scratch for integration
  std::vector<std::uint8_t> mark;
  std::vector<TsdfSlot*> band;
  /// Per pixel of the last intrinsics seen: the unit viewing ray in the camera frame and the
  /// ray length per metre of depth (x, y, z, len), so a frame costs no division or square root
  /// per pixel for them.
  struct PixelRays {
    int width = 0, height = 0;
    double fx = 0, fy = 0, cx = 0, cy = 0;
    std::vector<double> rays;
    const double* get(int w, int h, double fx, double fy, double cx, double cy);
  } pixel_rays;
  std::vector<float> incidence;  // per-pixel incidence cosines of the current frame

  // ESDF working state
  BucketQueue lower, raise;
  std::optional<Eigen::Vector3d> last_sphere_centre;
  std::vector<EsdfSlot*> touched_esdf;

  TsdfSlot* tsdf_slot(const BlockIndex& b, bool* allocated = nullptr);
  TsdfSlot* find_tsdf(const BlockIndex& b) const {
    auto it = tsdf.find(b);
    return it == tsdf.end() ? nullptr : it->second.get();
  }
  EsdfSlot* esdf_slot(const BlockIndex& b);
  void mark_dirty(TsdfSlot* s) {
    if (!s->dirty) {
      s->dirty = true;
      dirty.push_back(s);
    }
  }

  // ESDF steps (esdf_update.cpp)
  EsdfStats update_esdf(const std::optional<Eigen::Vector3d>& robot);
  void apply_spheres(const Eigen::Vector3d& centre, EsdfStats& st);
  void seed_from_tsdf(EsdfSlot* s, EsdfStats& st);
  void pull(EsdfSlot* s, int i);
  void reset_and_raise(EsdfSlot* s, int i);
  void raise_children_if_worse(EsdfSlot* s, int i, float old_d, float new_d);
  void push_lower(EsdfSlot* s, int i);
  void propagate(EsdfStats& st);
};

/// Amanatides & Woo (1987) traversal of the integer cells of pitch 1/inv_cell crossed by the
/// segment a -> b; calls f(ix, iy, iz) for each, in order. Returns false if f asked to stop.
template <typename F>
bool traverse_cells(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double inv_cell, F&& f) {
  const Eigen::Vector3d ga = a * inv_cell, gb = b * inv_cell;
  int c[3] = {static_cast<int>(std::floor(ga.x())), static_cast<int>(std::floor(ga.y())),
              static_cast<int>(std::floor(ga.z()))};
  const int e[3] = {static_cast<int>(std::floor(gb.x())), static_cast<int>(std::floor(gb.y())),
                    static_cast<int>(std::floor(gb.z()))};
  const Eigen::Vector3d d = gb - ga;
  int step[3];
  double t_max[3], t_delta[3];
  for (int k = 0; k < 3; ++k) {
    if (d[k] > 0) {
      step[k] = 1;
      t_delta[k] = 1.0 / d[k];
      t_max[k] = (c[k] + 1 - ga[k]) * t_delta[k];
    } else if (d[k] < 0) {
      step[k] = -1;
      t_delta[k] = -1.0 / d[k];
      t_max[k] = (ga[k] - c[k]) * t_delta[k];
    } else {
      step[k] = 0;
      t_delta[k] = 1e300;
      t_max[k] = 1e300;
    }
  }
  const int max_steps = std::abs(e[0] - c[0]) + std::abs(e[1] - c[1]) + std::abs(e[2] - c[2]) + 1;
  for (int n = 0; n < max_steps; ++n) {
    if (!f(c[0], c[1], c[2])) return false;
    const int k = t_max[0] < t_max[1] ? (t_max[0] < t_max[2] ? 0 : 2) : (t_max[1] < t_max[2] ? 1 : 2);
    if (t_max[k] > 1.0) break;
    c[k] += step[k];
    t_max[k] += t_delta[k];
  }
  return true;
}

}  // namespace augplan::maps
