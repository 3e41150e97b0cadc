#include "augplan/maps_octomap/incremental_edt.hpp"

#include <array>
#include <cmath>
#include <functional>
#include <algorithm>
#include <stdexcept>
#include <string>

namespace augplan::maps_octomap {

namespace {

constexpr std::int32_t kFar = DistanceChunk::kFar;
constexpr std::uint8_t kRaise = DistanceChunk::kRaise, kQueued = DistanceChunk::kQueued;
constexpr std::uint8_t kTransient = kRaise | kQueued;  // bits of an update in progress

/// Whether a voxel with these flags is an obstacle: occupied, or unknown when unknown space is
/// an obstacle or the voxel is hallucinated.
bool is_obstacle_flags(std::uint8_t f, bool unknown_is_occupied) {
  const auto s = static_cast<Occupancy>(f & DistanceChunk::kStateMask);
  return s == Occupancy::Occupied ||
         (s == Occupancy::Unknown && (unknown_is_occupied || (f & DistanceChunk::kHallucinated)));
}

bool unmarked_flags(std::uint8_t f) {
  return static_cast<Occupancy>(f & DistanceChunk::kStateMask) == Occupancy::Unknown &&
         !(f & DistanceChunk::kHallucinated);
}


/// The 26 neighbours of a voxel (z, then y, then x outermost to innermost: the order every wave
/// visits them in), with their cell index offset inside a chunk.
struct NeighbourStep {
  int dx, dy, dz, di;
};
constexpr std::array<NeighbourStep, 26> make_neighbour_steps() {
  std::array<NeighbourStep, 26> out{};
  int n = 0;
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if ((dx | dy | dz) != 0)
          out[n++] = {dx, dy, dz, (dz * DistanceChunk::kSide + dy) * DistanceChunk::kSide + dx};
  return out;
}
constexpr std::array<NeighbourStep, 26> kNeighbourSteps = make_neighbour_steps();

/// For each cell of a chunk and each of kNeighbourSteps: which chunk the neighbour lies in (as
/// (bz + 1) * 9 + (by + 1) * 3 + (bx + 1) for the chunk offset b) and its cell there.
struct BorderTable {
  std::array<std::array<std::uint8_t, 26>, DistanceChunk::kCells> chunk;
  std::array<std::array<std::uint16_t, 26>, DistanceChunk::kCells> cell;
  BorderTable() {
    constexpr int S = DistanceChunk::kSide;
    for (int z = 0; z < S; ++z)
      for (int y = 0; y < S; ++y)
        for (int x = 0; x < S; ++x) {
          const int i = DistanceChunk::local_index(x, y, z);
          for (int k = 0; k < 26; ++k) {
            const NeighbourStep& st = kNeighbourSteps[k];
            const int n[3] = {x + st.dx, y + st.dy, z + st.dz};
            int b[3];
            for (int a = 0; a < 3; ++a) b[a] = n[a] < 0 ? -1 : (n[a] >= S ? 1 : 0);
            chunk[i][k] = static_cast<std::uint8_t>((b[2] + 1) * 9 + (b[1] + 1) * 3 + (b[0] + 1));
            cell[i][k] = static_cast<std::uint16_t>(DistanceChunk::local_index(n[0] - b[0] * S, n[1] - b[1] * S, n[2] - b[2] * S));
          }
        }
  }
};
const BorderTable& border_table() {
  static const BorderTable table;
  return table;
}

struct Entry {
  std::int32_t key;  // squared distance in voxels
  int x, y, z;
};

/// Entries bucketed by their squared distance in voxels, popped smallest first, as DynamicEDT3D's
/// bucket queue; a push below the current bucket moves it back.
class BucketQueue {
 public:
  void reset(std::int32_t max_key) { buckets_.resize(static_cast<std::size_t>(max_key) + 2); }
  bool empty() const { return size_ == 0; }
  void push(std::int32_t key, const VoxelIndex& v) {
    const std::size_t b = std::min(static_cast<std::size_t>(key), buckets_.size() - 1);
    buckets_[b].push_back({key, v.x(), v.y(), v.z()});
    ++size_;
    if (b < next_) next_ = b;
  }
  Entry pop() {
    while (buckets_[next_].empty()) ++next_;
    const Entry e = buckets_[next_].back();
    buckets_[next_].pop_back();
    --size_;
    return e;
  }

 private:
  std::vector<std::vector<Entry>> buckets_;
  std::size_t next_ = 0, size_ = 0;
};

}  // namespace

struct IncrementalEdt::Impl {
  double resolution;
  double max_distance;
  bool unknown_is_occupied;
  bool through_unknown;
  std::int32_t max_sq;  // squared clamp in voxels: farther obstacles are not recorded
  std::unordered_map<Eigen::Vector3i, std::shared_ptr<DistanceChunk>, ChunkIndexHash> chunks;
  BucketQueue open;

  // Chunks looked up since the last field(), direct-mapped by hash: `owned` once writable() made
  // the chunk this object's alone (a chunk that a view shares is copied once), after which its
  // pointer stays valid until the next field() (which clears the cache). A read takes whatever
  // the slot holds: the copy-on-write of chunk c happens in c's own slot.
  struct Slot {
    Eigen::Vector3i chunk{0, 0, 0};
    DistanceChunk* ptr = nullptr;
    bool owned = false;
  };
  std::array<Slot, 256> cache{};

  void clear_cache() { cache.fill(Slot{}); }

  DistanceChunk* writable(const Eigen::Vector3i& c) {
    Slot& slot = cache[ChunkIndexHash{}(c) & 255];
    if (slot.ptr && slot.owned && slot.chunk == c) return slot.ptr;
    const auto it = chunks.find(c);
    if (it == chunks.end()) return nullptr;
    if (it->second.use_count() > 1) it->second = std::make_shared<DistanceChunk>(*it->second);
    slot = {c, it->second.get(), true};
    return slot.ptr;
  }

  const DistanceChunk* readable(const Eigen::Vector3i& c) {
    Slot& slot = cache[ChunkIndexHash{}(c) & 255];
    if (slot.ptr && slot.chunk == c) return slot.ptr;
    const auto it = chunks.find(c);
    if (it == chunks.end()) return nullptr;
    if (!slot.owned) slot = {c, it->second.get(), false};  // an owned slot is worth more: keep it
    return it->second.get();
  }

  DistanceChunk* allocate(const Eigen::Vector3i& c) {
    auto chunk = std::make_shared<DistanceChunk>();
    chunk->flags.fill(static_cast<std::uint8_t>(Occupancy::Unknown));
    chunk->obstacle.fill({0, 0, 0});
    // Unknown as obstacle: every voxel is its own nearest obstacle, as it was before allocation.
    chunk->sqdist.fill(unknown_is_occupied ? 0 : kFar);
    DistanceChunk* p = chunk.get();
    chunks.emplace(c, std::move(chunk));
    if (!unknown_is_occupied && through_unknown) wake_borders(c);
    return p;
  }

  // Without unknown obstacles a new chunk starts with no distances: the voxels of the
  // neighbouring chunks that touch it lower into it again.
  void wake_borders(const Eigen::Vector3i& c) {
    constexpr int S = DistanceChunk::kSide;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (dx == 0 && dy == 0 && dz == 0) continue;
          const Eigen::Vector3i nc = c + Eigen::Vector3i(dx, dy, dz);
          DistanceChunk* n = writable(nc);
          if (!n) continue;
          // The layer of n facing c, per axis: all of it along an axis where they are level,
          // else the one plane of n next to c.
          const auto lo = [](int d) { return d > 0 ? 0 : (d < 0 ? S - 1 : 0); };
          const auto hi = [](int d) { return d > 0 ? 0 : S - 1; };
          for (int z = lo(dz); z <= hi(dz); ++z)
            for (int y = lo(dy); y <= hi(dy); ++y)
              for (int x = lo(dx); x <= hi(dx); ++x) {
                const int i = DistanceChunk::local_index(x, y, z);
                if (n->sqdist[i] < kFar) push_again(nc * S + Eigen::Vector3i(x, y, z), n, i);
              }
        }
  }

  // Queue entries: a raise (its key is the old distance, the kRaise flag decides), a changed
  // distance (always queued, marked kQueued), or a voxel to lower from again with its distance
  // unchanged (queued only if no entry with that distance is waiting: a raise wave reaches the
  // same valid voxel from up to 26 cleared neighbours).
  void push_raise(const VoxelIndex& v, std::int32_t key) { open.push(key, v); }
  void push_changed(const VoxelIndex& v, DistanceChunk* ch, int i) {
    ch->flags[i] |= kQueued;
    open.push(ch->sqdist[i], v);
  }
  void push_again(const VoxelIndex& v, DistanceChunk* ch, int i) {
    if (ch->flags[i] & kQueued) return;
    push_changed(v, ch, i);
  }

  bool is_obstacle(const VoxelIndex& v) {
    const DistanceChunk* ch = readable(chunk_of(v));
    if (!ch) return unknown_is_occupied;
    return is_obstacle_flags(ch->flags[cell_of(v)], unknown_is_occupied);
  }

  // Calls f(step, its chunk or nullptr, its cell) for the 26 neighbours v + step of v (in
  // kNeighbourSteps' order), whose chunk is `ch`. The chunks around are looked up once per call,
  // and only on the sides where v touches its chunk's border; cells and chunks come from the table.
  template <class F>
  void for_neighbours(const VoxelIndex& v, DistanceChunk* ch, F&& f) {
    const int l[3] = {v.x() & 7, v.y() & 7, v.z() & 7};
    DistanceChunk* around[27];  // by BorderTable's chunk code
    const Eigen::Vector3i c = chunk_of(v);
    for (int bz = l[2] == 0 ? -1 : 0; bz <= (l[2] == 7 ? 1 : 0); ++bz)
      for (int by = l[1] == 0 ? -1 : 0; by <= (l[1] == 7 ? 1 : 0); ++by)
        for (int bx = l[0] == 0 ? -1 : 0; bx <= (l[0] == 7 ? 1 : 0); ++bx)
          around[(bz + 1) * 9 + (by + 1) * 3 + (bx + 1)] =
              (bx | by | bz) == 0 ? ch : writable(c + Eigen::Vector3i(bx, by, bz));
    const BorderTable& table = border_table();
    const int i = cell_of(v);
    for (int k = 0; k < 26; ++k) f(kNeighbourSteps[k], around[table.chunk[i][k]], table.cell[i][k]);
  }

  static VoxelIndex neighbour(const VoxelIndex& v, const NeighbourStep& st) {
    return {v.x() + st.dx, v.y() + st.dy, v.z() + st.dz};
  }

  void raise(const VoxelIndex& v, DistanceChunk* ch, int i) {
    for_neighbours(v, ch, [&](const NeighbourStep& st, DistanceChunk* nch, int ni) {
      const VoxelIndex n = neighbour(v, st);
      if (!nch) {
        // An unallocated neighbour is an obstacle when unknown is: it seeds v directly.
        if (unknown_is_occupied) {
          const std::int32_t d = (n - v).squaredNorm();
          if (d < ch->sqdist[i]) {
            ch->sqdist[i] = d;
            ch->obstacle[i] = {static_cast<std::int16_t>(n.x() - v.x()), static_cast<std::int16_t>(n.y() - v.y()),
                               static_cast<std::int16_t>(n.z() - v.z())};
          }
        }
        return;
      }
      if ((nch->flags[ni] & kRaise) || nch->sqdist[ni] >= kFar) return;
      const auto& o = nch->obstacle[ni];
      if (!is_obstacle(n + Eigen::Vector3i(o[0], o[1], o[2]))) {
        const std::int32_t old = nch->sqdist[ni];
        nch->sqdist[ni] = kFar;
        nch->flags[ni] = static_cast<std::uint8_t>((nch->flags[ni] & ~kQueued) | kRaise);
        push_raise(n, old);
      } else {
        push_again(n, nch, ni);  // n lowers into the cleared region
      }
    });
    ch->flags[i] &= static_cast<std::uint8_t>(~kRaise);
    if (ch->sqdist[i] < kFar) push_changed(v, ch, i);
  }

  void lower(const VoxelIndex& v, DistanceChunk* ch, int i) {
    const auto off = ch->obstacle[i];  // a copy: the neighbours' writes cannot alias it
    const int lx = v.x() & 7, ly = v.y() & 7, lz = v.z() & 7;
    if (lx > 0 && lx < 7 && ly > 0 && ly < 7 && lz > 0 && lz < 7) {
      // Inside its chunk (about half of the voxels a wave visits): the 26 neighbours are cells
      // of the same chunk at fixed index offsets, in kNeighbourSteps' order as for_neighbours
      // visits them, so that the queue - and every distance - is the same.
      for (const NeighbourStep& st : kNeighbourSteps) lower_into(v, off, st, ch, i + st.di);
      return;
    }
    for_neighbours(v, ch, [&](const NeighbourStep& st, DistanceChunk* nch, int ni) {
      if (nch) lower_into(v, off, st, nch, ni);
    });
  }

  // One neighbour n = v + st (cell ni of chunk nch) of a lowering voxel v whose nearest obstacle
  // lies at `off` from it: n takes that obstacle when it is nearer than n's own.
  void lower_into(const VoxelIndex& v, const std::array<std::int16_t, 3>& off, const NeighbourStep& st,
                  DistanceChunk* nch, int ni) {
    if ((nch->flags[ni] & kRaise) || (!through_unknown && unmarked_flags(nch->flags[ni]))) return;
    const int rx = off[0] - st.dx, ry = off[1] - st.dy, rz = off[2] - st.dz;
    const std::int32_t d = rx * rx + ry * ry + rz * rz;
    if (d > max_sq || d >= nch->sqdist[ni]) return;
    nch->sqdist[ni] = d;
    nch->obstacle[ni] = {static_cast<std::int16_t>(rx), static_cast<std::int16_t>(ry), static_cast<std::int16_t>(rz)};
    push_changed(neighbour(v, st), nch, ni);
  }
};

IncrementalEdt::IncrementalEdt(double resolution, double max_distance, bool unknown_is_occupied, bool through_unknown)
    : impl_(std::make_unique<Impl>()) {
  if (!(resolution > 0) || !(max_distance > 0))
    throw std::invalid_argument("distance field needs a positive resolution and max_distance");
  if (!(max_distance / resolution <= 1000.0))
    throw std::invalid_argument("distance field: max_distance / resolution = " +
                                std::to_string(max_distance / resolution) + " voxels exceeds 1000");
  impl_->resolution = resolution;
  impl_->max_distance = max_distance;
  impl_->unknown_is_occupied = unknown_is_occupied;
  impl_->through_unknown = through_unknown;
  const double max_voxels = max_distance / resolution;
  impl_->max_sq = static_cast<std::int32_t>(std::floor(max_voxels * max_voxels));
  impl_->open.reset(impl_->max_sq + 8);
}

IncrementalEdt::~IncrementalEdt() = default;

std::uint8_t IncrementalEdt::flags(const VoxelIndex& v) const {
  const DistanceChunk* ch = impl_->readable(chunk_of(v));
  return ch ? ch->flags[cell_of(v)] : 0;
}

void IncrementalEdt::set(const VoxelIndex& v, Occupancy state, bool assumed_free, bool saturated_free,
                         bool saturated_occupied) {
  auto& im = *impl_;
  const Eigen::Vector3i c = chunk_of(v);
  const int i = cell_of(v);
  auto flags = static_cast<std::uint8_t>(static_cast<std::uint8_t>(state) |
                                         (assumed_free ? DistanceChunk::kAssumedFree : 0) |
                                         (saturated_free ? DistanceChunk::kSaturatedFree : 0) |
                                         (saturated_occupied ? DistanceChunk::kSaturatedOccupied : 0));
  const DistanceChunk* current = im.readable(c);
  // A voxel still unknown keeps its hallucination; an observed one loses it.
  if (current && state == Occupancy::Unknown)
    flags |= static_cast<std::uint8_t>(current->flags[i] & DistanceChunk::kHallucinated);
  // Unchanged: no write, so that a chunk shared with a view is not copied for nothing.
  if (current && (current->flags[i] & ~kTransient) == flags) return;
  DistanceChunk* ch = im.writable(c);
  if (!ch) ch = im.allocate(c);
  const bool was = is_obstacle_flags(ch->flags[i], im.unknown_is_occupied);
  const bool now = is_obstacle_flags(flags, im.unknown_is_occupied);
  const bool was_unmarked = unmarked_flags(ch->flags[i]), now_unmarked = unmarked_flags(flags);
  ch->unmarked += int(now_unmarked) - int(was_unmarked);
  ch->flags[i] = static_cast<std::uint8_t>((ch->flags[i] & kTransient) | flags);
  if (was == now) {
    if (!im.through_unknown && !now && was_unmarked != now_unmarked) {
      if (now_unmarked) {
        ch->sqdist[i] = kFar;  // back to unknown: no distance (the voxels it relayed to keep theirs)
      } else {
        // Became known: the neighbours with a distance lower into it.
        im.for_neighbours(v, ch, [&](const NeighbourStep& st, DistanceChunk* nch, int ni) {
          if (nch && !(nch->flags[ni] & kRaise) && nch->sqdist[ni] < kFar) im.push_again(Impl::neighbour(v, st), nch, ni);
        });
      }
    }
    return;
  }
  if (now) {
    ch->sqdist[i] = 0;
    ch->obstacle[i] = {0, 0, 0};
    im.push_changed(v, ch, i);
  } else {
    ch->sqdist[i] = kFar;
    ch->flags[i] = static_cast<std::uint8_t>((ch->flags[i] & ~kQueued) | kRaise);
    im.push_raise(v, 0);
  }
}

std::size_t IncrementalEdt::hallucinate(const Eigen::Vector3d& centre, double radius) {
  auto& im = *impl_;
  if (!(radius > 0) || !centre.allFinite()) return 0;
  constexpr int S = DistanceChunk::kSide;
  const double res = im.resolution, side = res * S, r2 = radius * radius;
  const auto floor_div = [](double x, double d) { return static_cast<int>(std::floor(x / d)); };
  std::size_t marked = 0;
  for (int cz = floor_div(centre.z() - radius, side); cz <= floor_div(centre.z() + radius, side); ++cz)
    for (int cy = floor_div(centre.y() - radius, side); cy <= floor_div(centre.y() + radius, side); ++cy)
      for (int cx = floor_div(centre.x() - radius, side); cx <= floor_div(centre.x() + radius, side); ++cx) {
        const Eigen::Vector3i c(cx, cy, cz);
        const Eigen::Vector3d lo = c.cast<double>() * side;
        const Eigen::Vector3d q = centre.cwiseMax(lo).cwiseMin(lo + Eigen::Vector3d::Constant(side));
        if ((q - centre).squaredNorm() > r2) continue;  // the chunk lies outside the sphere
        if (const DistanceChunk* current = im.readable(c); current && current->unmarked == 0) continue;
        DistanceChunk* ch = im.writable(c);
        if (!ch) ch = im.allocate(c);
        for (int z = 0; z < S; ++z)
          for (int y = 0; y < S; ++y)
            for (int x = 0; x < S; ++x) {
              const int i = DistanceChunk::local_index(x, y, z);
              if (!unmarked_flags(ch->flags[i])) continue;
              const Eigen::Vector3d p = lo + (Eigen::Vector3d(x, y, z) + Eigen::Vector3d::Constant(0.5)) * res;
              if ((p - centre).squaredNorm() > r2) continue;
              const bool was = is_obstacle_flags(ch->flags[i], im.unknown_is_occupied);
              ch->flags[i] |= DistanceChunk::kHallucinated;
              --ch->unmarked;
              ++marked;
              if (!was) {
                ch->sqdist[i] = 0;
                ch->obstacle[i] = {0, 0, 0};
                im.push_changed(c * S + Eigen::Vector3i(x, y, z), ch, i);
              }
            }
      }
  return marked;
}

std::size_t IncrementalEdt::update() {
  auto& im = *impl_;
  std::size_t processed = 0;
  while (!im.open.empty()) {
    const Entry e = im.open.pop();
    const VoxelIndex v(e.x, e.y, e.z);
    DistanceChunk* ch = im.writable(chunk_of(v));
    if (!ch) continue;
    const int i = cell_of(v);
    ++processed;
    if (ch->flags[i] & kRaise) {
      im.raise(v, ch, i);
    } else if (ch->sqdist[i] < kFar && e.key == ch->sqdist[i] && (ch->flags[i] & kQueued)) {
      // (else stale: queued again with a smaller distance, raised since, or a duplicate)
      ch->flags[i] &= static_cast<std::uint8_t>(~kQueued);
      const auto& o = ch->obstacle[i];
      if (im.is_obstacle(v + Eigen::Vector3i(o[0], o[1], o[2]))) im.lower(v, ch, i);
    }
  }
  return processed;
}

std::shared_ptr<const DistanceField> IncrementalEdt::field(const std::optional<Eigen::AlignedBox3d>& box) const {
  auto& im = *impl_;
  im.clear_cache();  // the chunks become shared: the next write copies them
  auto f = std::make_shared<DistanceField>();
  f->resolution = im.resolution;
  f->max_distance = im.max_distance;
  f->unknown_is_occupied = im.unknown_is_occupied;
  f->through_unknown = im.through_unknown;
  f->box = box;
  f->chunks.reserve(im.chunks.size());
  for (const auto& [c, p] : im.chunks) f->chunks.emplace(c, p);
  f->index_chunks();
  return f;
}

double IncrementalEdt::memory_mb() const {
  return impl_->chunks.size() * sizeof(DistanceChunk) / (1024.0 * 1024.0);
}

}  // namespace augplan::maps_octomap
