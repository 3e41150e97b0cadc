// augplan maps — incremental ESDF from the TSDF (voxblox, Oleynikova et al. IROS 2017, Sec. IV).
//
// Voxels with |tsdf| < fixed band are sources ("fixed") and take the TSDF distance. Every other
// observed voxel holds the length of the shortest 26-connected path to a fixed voxel plus that
// voxel's distance (quasi-Euclidean: steps of 1, sqrt 2, sqrt 3 voxels), saturated at
// max_distance, with the sign of its TSDF value (free space positive, inside negative; paths do
// not cross between the two sides except through fixed voxels). Each voxel remembers the
// neighbour it was reached from (parent). After a TSDF update:
//  * a fixed voxel whose distance changed by >= min_diff, or any voxel that stopped being a
//    source or changed side, "raises": the subtree hanging off it through parent links is reset
//    to +-max_distance (raise wavefront) and the neighbours of the reset region are queued;
//  * changed sources and the reset region's border then re-propagate (lower wavefront) through a
//    bucketed priority queue ordered by |distance|, in which a voxel whose distance falls below
//    its bucket is queued again under the current key (fewer repeated expansions; tests/maps).
// The result equals a from-scratch computation (same shortest paths), see tests/maps.
#include <chrono>
#include <cmath>

#include "mapper_impl.hpp"

namespace augplan::maps {

NeighbourTable::NeighbourTable() {
  for (int z = 0; z < kVoxelsPerSide; ++z)
    for (int y = 0; y < kVoxelsPerSide; ++y)
      for (int x = 0; x < kVoxelsPerSide; ++x) {
        const int i = local_index(x, y, z);
        for (int dz = -1; dz <= 1; ++dz)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              const int k = dir_code(dx, dy, dz);
              const int nx = x + dx, ny = y + dy, nz = z + dz;
              const int bx = nx < 0 ? -1 : (nx >= kVoxelsPerSide ? 1 : 0);
              const int by = ny < 0 ? -1 : (ny >= kVoxelsPerSide ? 1 : 0);
              const int bz = nz < 0 ? -1 : (nz >= kVoxelsPerSide ? 1 : 0);
              block[i][k] = static_cast<std::uint8_t>(dir_code(bx, by, bz));
              local[i][k] = static_cast<std::uint16_t>(local_index(nx - bx * kVoxelsPerSide, ny - by * kVoxelsPerSide,
                                                                   nz - bz * kVoxelsPerSide));
              step[k] = std::sqrt(static_cast<float>(dx * dx + dy * dy + dz * dz));
            }
      }
}

const NeighbourTable& NeighbourTable::get() {
  static const NeighbourTable table;
  return table;
}

void BucketQueue::reset(double bucket_width, double max_key) {
  inv_width_ = 1.0 / bucket_width;
  const std::size_t n = static_cast<std::size_t>(std::ceil(max_key * inv_width_)) + 2;
  buckets_.resize(n);
  for (auto& b : buckets_) b.clear();
  current_ = 0;
  size_ = 0;
}

void BucketQueue::push(EsdfSlot* s, int voxel, std::uint16_t b) {
  buckets_[b].push_back({s, static_cast<std::uint16_t>(voxel)});
  if (b < current_) current_ = b;
  ++size_;
}

bool BucketQueue::pop(Entry* e, std::uint16_t* bucket) {
  if (size_ == 0) return false;
  while (buckets_[current_].empty()) ++current_;
  *bucket = static_cast<std::uint16_t>(current_);
  *e = buckets_[current_].back();
  buckets_[current_].pop_back();
  --size_;
  return true;
}

EsdfSlot* TsdfEsdfMapper::Impl::esdf_slot(const BlockIndex& b) {
  auto [it, inserted] = esdf.try_emplace(b);
  if (!inserted) return it->second.get();
  it->second = std::make_unique<EsdfSlot>();
  EsdfSlot* s = it->second.get();
  s->index = b;
  s->nbr[kSelfDir] = s;
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int k = dir_code(dx, dy, dz);
        if (k == kSelfDir) continue;
        auto n = esdf.find({b.x + dx, b.y + dy, b.z + dz});
        if (n == esdf.end()) continue;
        s->nbr[k] = n->second.get();
        n->second->nbr[opposite_dir(k)] = s;
      }
  if (TsdfSlot* t = find_tsdf(b)) {
    s->tsdf = t;
    t->esdf = s;
  }
  return s;
}

namespace {
struct Scratch {
  std::vector<BucketQueue::Entry> raise_stack;
};
thread_local Scratch g_scratch;

inline EsdfBlock& wr(EsdfSlot* s) { return s->block.write(); }
inline const EsdfBlock& rd(const EsdfSlot* s) { return *s->block.data; }
}  // namespace

void TsdfEsdfMapper::Impl::push_lower(EsdfSlot* s, int i) {
  // A voxel whose distance fell below the bucket it waits in is queued again in the right one
  // (the older entry is skipped when popped): expanded at its final distance, it does not
  // improve neighbours that were expanded before it and must be expanded again.
  const std::uint16_t b = lower.bucket_of(rd(s).distance[i]);
  if (s->queued_bucket[i] <= b) return;
  s->queued_bucket[i] = b;
  lower.push(s, i, b);
}

void TsdfEsdfMapper::Impl::reset_and_raise(EsdfSlot* s, int i) {
  EsdfBlock& b = wr(s);
  const float max_d = static_cast<float>(cfg.esdf_max_distance);
  b.distance[i] = (b.flags[i] & kEsdfInside) ? -max_d : max_d;
  b.parent[i] = kNoParent;
  g_scratch.raise_stack.push_back({s, static_cast<std::uint16_t>(i)});
}

void TsdfEsdfMapper::Impl::raise_children_if_worse(EsdfSlot* s, int i, float old_d, float new_d) {
  const bool out_worse = new_d > old_d, in_worse = new_d < old_d;
  if (!out_worse && !in_worse) return;
  const NeighbourTable& T = NeighbourTable::get();
  for (int k = 0; k < 27; ++k) {
    if (k == kSelfDir) continue;
    EsdfSlot* n = s->nbr[T.block[i][k]];
    if (!n) continue;
    const int j = T.local[i][k];
    const EsdfBlock& nb = rd(n);
    const std::uint8_t fl = nb.flags[j];
    if (!(fl & kEsdfObserved) || (fl & kEsdfFixed) || nb.parent[j] != opposite_dir(k)) continue;
    if ((fl & kEsdfInside) ? in_worse : out_worse) reset_and_raise(n, j);
  }
}

void TsdfEsdfMapper::Impl::pull(EsdfSlot* s, int i) {
  const NeighbourTable& T = NeighbourTable::get();
  const float vs = static_cast<float>(cfg.voxel_size), max_d = static_cast<float>(cfg.esdf_max_distance);
  EsdfBlock& b = wr(s);
  const bool inside = b.flags[i] & kEsdfInside;
  float best = inside ? -max_d : max_d;
  std::uint8_t parent = kNoParent;
  for (int k = 0; k < 27; ++k) {
    if (k == kSelfDir) continue;
    const EsdfSlot* n = s->nbr[T.block[i][k]];
    if (!n) continue;
    const int j = T.local[i][k];
    const std::uint8_t fl = rd(n).flags[j];
    if (!(fl & kEsdfObserved)) continue;
    const bool n_fixed = fl & kEsdfFixed, n_inside = fl & kEsdfInside;
    if (!n_fixed && n_inside != inside) continue;
    const float nd = rd(n).distance[j];
    if (!inside) {
      const float cand = nd + T.step[k] * vs;
      if (cand < best) best = cand, parent = static_cast<std::uint8_t>(k);
    } else {
      const float cand = nd - T.step[k] * vs;
      if (cand > best) best = cand, parent = static_cast<std::uint8_t>(k);
    }
  }
  b.distance[i] = best;
  b.parent[i] = parent;
}

void TsdfEsdfMapper::Impl::seed_from_tsdf(EsdfSlot* s, EsdfStats& st) {
  if (!s->tsdf) return;
  const TsdfBlock& tb = s->tsdf->block.read();
  // Free-space voxels sit at exactly +truncation, but the running average can land an ulp
  // below it; keep those out of the fixed band.
  const float band = static_cast<float>(cfg.fixed_band()) * (1.0f - 1e-4f);
  const float min_w = static_cast<float>(cfg.min_weight);
  const float min_diff = static_cast<float>(cfg.esdf_min_diff);
  const float max_d = static_cast<float>(cfg.esdf_max_distance);
  // Sources known only from uncertain predictions move k b towards the free side (the header's
  // esdf_uncertainty_scales); inside or outside stays the TSDF's sign.
  const float offset_per_step = static_cast<float>(cfg.esdf_uncertainty_scales) * kTsdfScaleStep;
  for (int i = 0; i < kVoxelsPerBlock; ++i) {
    const TsdfVoxel& tv = tb.voxels[i];
    if (tv.weight < min_w) continue;
    const std::uint8_t fl = rd(s).flags[i];
    const float od = rd(s).distance[i];
    const bool inside = tv.distance < 0;
    if (std::fabs(tv.distance) < band) {
      const float source = tv.distance - offset_per_step * float(tv.scale);
      if ((fl & kEsdfFixed) && !(fl & kEsdfHallucinated) && std::fabs(source - od) < min_diff) continue;
      if (fl & kEsdfObserved) raise_children_if_worse(s, i, od, source);
      else --s->unknown;
      EsdfBlock& b = wr(s);
      b.distance[i] = source;
      b.flags[i] = kEsdfObserved | kEsdfFixed | (inside ? kEsdfInside : 0);
      b.parent[i] = kNoParent;
      push_lower(s, i);
    } else {
      if ((fl & kEsdfObserved) && !(fl & (kEsdfFixed | kEsdfHallucinated)) && bool(fl & kEsdfInside) == inside)
        continue;
      const bool was = fl & kEsdfObserved;
      EsdfBlock& b = wr(s);
      b.flags[i] = kEsdfObserved | (inside ? kEsdfInside : 0);
      if (was) {
        reset_and_raise(s, i);
      } else {
        --s->unknown;
        b.distance[i] = inside ? -max_d : max_d;
        pull(s, i);
        push_lower(s, i);
      }
    }
    ++st.voxels_changed;
  }
}

void TsdfEsdfMapper::Impl::apply_spheres(const Eigen::Vector3d& c, EsdfStats& st) {
  const double r_occ = cfg.occupied_sphere_radius, r_clear = cfg.clear_sphere_radius;
  const double r = std::max(r_occ, r_clear);
  if (r <= 0) return;
  const double vs = cfg.voxel_size;
  if (last_sphere_centre && (c - *last_sphere_centre).norm() < 0.5 * vs) return;
  last_sphere_centre = c;
  const double bs = vs * kVoxelsPerSide, inv_bs = 1.0 / bs;
  const float max_d = static_cast<float>(cfg.esdf_max_distance);
  const double r2 = r * r, r_occ2 = r_occ * r_occ, r_clear2 = r_clear * r_clear;
  for (int bz = grid_floor(c.z() - r, inv_bs); bz <= grid_floor(c.z() + r, inv_bs); ++bz)
    for (int by = grid_floor(c.y() - r, inv_bs); by <= grid_floor(c.y() + r, inv_bs); ++by)
      for (int bx = grid_floor(c.x() - r, inv_bs); bx <= grid_floor(c.x() + r, inv_bs); ++bx) {
        const Eigen::Vector3d lo(bx * bs, by * bs, bz * bs);
        const Eigen::Vector3d q = c.cwiseMax(lo).cwiseMin(lo + Eigen::Vector3d::Constant(bs));
        if ((q - c).squaredNorm() > r2) continue;
        auto it = esdf.find({bx, by, bz});
        EsdfSlot* s = it == esdf.end() ? esdf_slot({bx, by, bz}) : it->second.get();
        if (s->unknown == 0) continue;
        for (int z = 0; z < kVoxelsPerSide; ++z)
          for (int y = 0; y < kVoxelsPerSide; ++y)
            for (int x = 0; x < kVoxelsPerSide; ++x) {
              const int i = local_index(x, y, z);
              if (rd(s).flags[i] & kEsdfObserved) continue;
              const double d2 = (lo + Eigen::Vector3d(x + 0.5, y + 0.5, z + 0.5) * vs - c).squaredNorm();
              if (d2 > r2) continue;
              EsdfBlock& b = wr(s);
              --s->unknown;
              if (d2 <= r_clear2) {
                b.flags[i] = kEsdfObserved | kEsdfHallucinated;
                b.distance[i] = max_d;
                pull(s, i);
              } else if (d2 <= r_occ2) {
                // Obstacle boundary on the voxel's faces: a free neighbour gets half a voxel.
                b.flags[i] = kEsdfObserved | kEsdfFixed | kEsdfInside | kEsdfHallucinated;
                b.distance[i] = static_cast<float>(-0.5 * vs);
                b.parent[i] = kNoParent;
              } else {
                ++s->unknown;
                continue;
              }
              push_lower(s, i);
              ++st.voxels_changed;
            }
      }
}

void TsdfEsdfMapper::Impl::propagate(EsdfStats& st) {
  const NeighbourTable& T = NeighbourTable::get();
  auto& stack = g_scratch.raise_stack;
  while (!stack.empty()) {
    const BucketQueue::Entry e = stack.back();
    stack.pop_back();
    ++st.raised;
    for (int k = 0; k < 27; ++k) {
      if (k == kSelfDir) continue;
      EsdfSlot* n = e.slot->nbr[T.block[e.voxel][k]];
      if (!n) continue;
      const int j = T.local[e.voxel][k];
      const EsdfBlock& nb = rd(n);
      const std::uint8_t fl = nb.flags[j];
      if (!(fl & kEsdfObserved)) continue;
      if (!(fl & kEsdfFixed) && nb.parent[j] == opposite_dir(k)) reset_and_raise(n, j);
      else push_lower(n, j);
    }
  }
  const float vs = static_cast<float>(cfg.voxel_size), max_d = static_cast<float>(cfg.esdf_max_distance);
  constexpr float eps = 1e-6f;
  float steps[27];
  for (int k = 0; k < 27; ++k) steps[k] = T.step[k] * vs;
  BucketQueue::Entry e;
  std::uint16_t bucket;
  while (lower.pop(&e, &bucket)) {
    const int i = e.voxel;
    if (e.slot->queued_bucket[i] != bucket) continue;  // queued again in an earlier bucket
    e.slot->queued_bucket[i] = EsdfSlot::kNotQueued;
    ++st.lowered;
    const EsdfBlock& vb = rd(e.slot);
    const std::uint8_t vfl = vb.flags[i];
    if (!(vfl & kEsdfObserved)) continue;
    const float d = vb.distance[i];
    const bool v_fixed = vfl & kEsdfFixed, v_inside = vfl & kEsdfInside;
    const bool feeds_out = v_fixed || !v_inside, feeds_in = v_fixed || v_inside;
    for (int k = 0; k < 27; ++k) {
      if (k == kSelfDir) continue;
      EsdfSlot* n = e.slot->nbr[T.block[i][k]];
      if (!n) continue;
      const int j = T.local[i][k];
      const EsdfBlock& nb = rd(n);
      const std::uint8_t fl = nb.flags[j];
      if ((fl & (kEsdfObserved | kEsdfFixed)) != kEsdfObserved) continue;
      const float nd = nb.distance[j];
      if (!(fl & kEsdfInside)) {
        if (!feeds_out) continue;
        const float cand = d + steps[k];
        if (cand < nd - eps && cand <= max_d) {
          EsdfBlock& w = wr(n);
          w.distance[j] = cand;
          w.parent[j] = static_cast<std::uint8_t>(opposite_dir(k));
          push_lower(n, j);
        }
      } else {
        if (!feeds_in) continue;
        const float cand = d - steps[k];
        if (cand > nd + eps && cand >= -max_d) {
          EsdfBlock& w = wr(n);
          w.distance[j] = cand;
          w.parent[j] = static_cast<std::uint8_t>(opposite_dir(k));
          push_lower(n, j);
        }
      }
    }
  }
}

EsdfStats TsdfEsdfMapper::Impl::update_esdf(const std::optional<Eigen::Vector3d>& robot) {
  const auto t0 = std::chrono::steady_clock::now();
  EsdfStats st;
  lower.reset(cfg.voxel_size, cfg.esdf_max_distance);
  g_scratch.raise_stack.clear();
  for (TsdfSlot* t : dirty) {
    t->dirty = false;
    EsdfSlot* s = t->esdf ? t->esdf : esdf_slot(t->index);
    seed_from_tsdf(s, st);
    ++st.blocks_updated;
  }
  dirty.clear();
  if (robot) apply_spheres(*robot, st);
  propagate(st);
  st.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return st;
}

}  // namespace augplan::maps
