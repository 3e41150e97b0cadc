// Optimistic geodesic cost-to-go; see cost_to_go.hpp.
#include "augplan/explore/cost_to_go.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace augplan::explore {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Dijkstra's open set: each cell at most once with its current cost (decrease-key), the
/// smallest (cost, cell) first. Pops come in exactly the order of a heap of every (cost, cell)
/// ever pushed that skips the outdated ones (costs only fall, and a cell's cost is final when
/// it is popped: fl(c + w) >= c), but the heap holds the frontier only, not every push.
class OpenSet {
 public:
  struct Item {
    double cost;
    int cell;
  };
  explicit OpenSet(int cells) : slot_(cells, -1) {}
  bool empty() const { return heap_.empty(); }
  /// Insert `cell`, or lower its cost (the new cost is below the one it is queued with).
  void emplace(double cost, int cell) {
    int k = slot_[cell];
    if (k < 0) {
      k = static_cast<int>(heap_.size());
      heap_.push_back({cost, cell});
    } else {
      heap_[k].cost = cost;
    }
    up(k);
  }
  Item pop() {
    const Item top = heap_.front();
    slot_[top.cell] = -1;
    const Item last = heap_.back();
    heap_.pop_back();
    if (!heap_.empty()) {
      heap_[0] = last;
      down(0);
    }
    return top;
  }

 private:
  // Costs are never NaN: (cost, cell) lexicographically, as std::pair compares.
  static bool before(const Item& a, const Item& b) { return a.cost < b.cost || (a.cost == b.cost && a.cell < b.cell); }
  void place(int k, const Item& it) {
    heap_[k] = it;
    slot_[it.cell] = k;
  }
  void up(int k) {
    const Item it = heap_[k];
    while (k > 0) {
      const int p = (k - 1) / 2;
      if (!before(it, heap_[p])) break;
      place(k, heap_[p]);
      k = p;
    }
    place(k, it);
  }
  void down(int k) {
    const Item it = heap_[k];
    const int n = static_cast<int>(heap_.size());
    for (;;) {
      int c = 2 * k + 1;
      if (c >= n) break;
      if (c + 1 < n && before(heap_[c + 1], heap_[c])) ++c;
      if (!before(heap_[c], it)) break;
      place(k, heap_[c]);
      k = c;
    }
    place(k, it);
  }
  std::vector<Item> heap_;
  std::vector<int> slot_;  // position of each cell in heap_, -1 = not queued
};

}  // namespace

CostToGo CostToGo::compute(const MapQuery& map, const Eigen::Vector3d& position, const Eigen::Vector3d& goal,
                           const CostToGoOptions& o) {
  if (!(o.resolution > 0)) throw std::invalid_argument("guidance_resolution: must be > 0 m");
  if (!(o.margin >= 0)) throw std::invalid_argument("guidance_margin: must be >= 0 m");
  if (!(o.max_extent > 0)) throw std::invalid_argument("guidance_max_extent: must be > 0 m");
  if (!(o.clearance >= 0)) throw std::invalid_argument("guidance_clearance: must be >= 0 m");
  if (!(o.clearance_weight >= 0)) throw std::invalid_argument("guidance_clearance_weight: must be >= 0");
  CostToGo g;
  g.res_ = o.resolution;
  // The grid spans the vehicle, the goal and everything the map has observed (obstacles exist
  // only there; beyond it all is free), plus the margin: a detour that leaves the vehicle-goal box
  // (the door at the far end of a corridor) must be on the grid, or the guide has no answer.
  Eigen::Vector2d lo = position.head<2>().cwiseMin(goal.head<2>());
  Eigen::Vector2d hi = position.head<2>().cwiseMax(goal.head<2>());
  if (o.cover_map) {
    const Eigen::AlignedBox3d b = map.bounds();
    if (!b.isEmpty() && b.min().allFinite() && b.max().allFinite()) {
      lo = lo.cwiseMin(b.min().head<2>());
      hi = hi.cwiseMax(b.max().head<2>());
    }
  }
  lo.array() -= o.margin;
  hi.array() += o.margin;
  // Bounded size (a map gone astray must not make the guide cost seconds): keep the part around
  // the vehicle and the goal.
  for (int k = 0; k < 2; ++k) {
    const double extent = hi[k] - lo[k];
    if (extent <= o.max_extent) continue;
    const double a = std::min(position[k], goal[k]) - o.margin, c = std::max(position[k], goal[k]) + o.margin;
    const double extra = std::max(0.0, o.max_extent - (c - a));
    lo[k] = std::max(lo[k], a - 0.5 * extra);
    hi[k] = std::min(hi[k], c + 0.5 * extra);
  }
  g.origin_ = lo;
  g.nx_ = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / g.res_)));
  g.ny_ = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / g.res_)));
  const int n = g.nx_ * g.ny_;
  std::vector<char> obstacle(n, 0);
  const double z_lo = std::min(position.z(), goal.z()) - o.radius;
  const double z_hi = std::max(position.z(), goal.z()) + o.radius;

  // Observed obstacles in the flight slab, sampled at the map's voxel centres (exact for backends
  // on a grid aligned at the origin: map.tsdf, OctoMap). Unobserved space is free (the freespace
  // assumption), and observed_state() keeps map.tsdf's hallucinated obstacles out.
  const double vs = map.resolution();
  const auto cell = [vs](double v) { return static_cast<int>(std::floor(v / vs)); };
  const int kz0 = cell(z_lo), kz1 = cell(z_hi);
  int kx0 = cell(lo.x()), ky0 = cell(lo.y());
  int kx1 = cell(lo.x() + g.nx_ * g.res_), ky1 = cell(lo.y() + g.ny_ * g.res_);
  // Nothing is observed outside the map's bounds (MapQuery's contract): scan only the columns
  // within them (a voxel's margin kept), the grid's margin around them is free space.
  const Eigen::AlignedBox3d mb = map.bounds();
  if (mb.isEmpty() || !mb.min().allFinite() || !mb.max().allFinite() || mb.max().z() + vs < z_lo ||
      mb.min().z() - vs > z_hi) {
    kx1 = kx0 - 1;  // no observed voxel in the slab
  } else {
    kx0 = std::max(kx0, cell(mb.min().x()) - 1), kx1 = std::min(kx1, cell(mb.max().x()) + 1);
    ky0 = std::max(ky0, cell(mb.min().y()) - 1), ky1 = std::min(ky1, cell(mb.max().y()) + 1);
  }
  // A column's guide row depends on ky only: computed once per ky, not once per column.
  std::vector<int> row_of(std::max(0, ky1 - ky0 + 1));
  for (int ky = ky0; ky <= ky1; ++ky)
    row_of[ky - ky0] = static_cast<int>(std::floor(((ky + 0.5) * vs - lo.y()) / g.res_));
  for (int kx = kx0; kx <= kx1; ++kx) {
    const double x = (kx + 0.5) * vs;
    const int cx = static_cast<int>(std::floor((x - lo.x()) / g.res_));
    if (cx < 0 || cx >= g.nx_) continue;
    for (int ky = ky0; ky <= ky1; ++ky) {
      const double y = (ky + 0.5) * vs;
      const int cy = row_of[ky - ky0];
      if (cy < 0 || cy >= g.ny_ || obstacle[cy * g.nx_ + cx]) continue;
      // Every second voxel layer and the top one (the scan is most of a re-plan's time; the
      // hard checks on the ESDF keep safety, the guide only needs the walls and furniture).
      for (int kz = kz0;; kz = std::min(kz + 2, kz1)) {
        if (map.observed_state({x, y, (kz + 0.5) * vs}) == VoxelState::Occupied) {
          obstacle[cy * g.nx_ + cx] = 1;
          break;
        }
        if (kz == kz1) break;
      }
    }
  }

  // Inflate by the radius less half a cell: the obstacle may lie anywhere in its cell, and an
  // optimistic guide must not close a doorway that the vehicle fits through.
  g.blocked_.assign(n, 0);
  const double inflate = std::max(0.0, o.radius - 0.5 * g.res_);
  const int r = static_cast<int>(std::floor(inflate / g.res_));
  for (int cy = 0; cy < g.ny_; ++cy)
    for (int cx = 0; cx < g.nx_; ++cx) {
      if (!obstacle[cy * g.nx_ + cx]) continue;
      for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
          const int x = cx + dx, y = cy + dy;
          if (x < 0 || y < 0 || x >= g.nx_ || y >= g.ny_) continue;
          if (std::hypot(dx, dy) * g.res_ <= inflate + 1e-9) g.blocked_[y * g.nx_ + x] = 1;
        }
    }

  // Distance of every cell to the nearest observed obstacle cell, up to o.clearance (8-connected
  // multi-source Dijkstra, a "brushfire"): a step into a cell closer than that costs more, so the
  // guide runs down the middle of corridors and doorways instead of grazing the inflated walls
  // (a path that keeps only the radius leads the vehicle to within map error of the surface).
  std::vector<double> clearance;
  const bool weighted = o.clearance > 0 && o.clearance_weight > 0;
  const double diag = std::sqrt(2.0) * g.res_;
  if (weighted) {
    clearance.assign(n, kInf);
    OpenSet open(n);
    for (int i = 0; i < n; ++i)
      if (obstacle[i]) clearance[i] = 0.0, open.emplace(0.0, i);
    while (!open.empty()) {
      const auto [c, i] = open.pop();
      if (c >= o.clearance) continue;
      const int cx = i % g.nx_, cy = i / g.nx_;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int x = cx + dx, y = cy + dy;
          if ((!dx && !dy) || x < 0 || y < 0 || x >= g.nx_ || y >= g.ny_) continue;
          const int j = y * g.nx_ + x;
          const double nc = c + (dx && dy ? diag : g.res_);
          if (nc < clearance[j]) clearance[j] = nc, open.emplace(nc, j);
        }
    }
  }
  // A step's cost factor, per cell once rather than per relaxation (the same expression, so the
  // same costs).
  std::vector<double> step_factor(n, 1.0);
  if (weighted)
    for (int j = 0; j < n; ++j)
      step_factor[j] = 1.0 + o.clearance_weight * std::max(0.0, 1.0 - clearance[j] / o.clearance);

  // Dijkstra from the goal cell (seeded even when blocked: the goal is where we must get).
  g.cost_.assign(n, kInf);
  g.parent_.assign(n, -1);
  const int start = g.index(goal);
  if (start < 0) return g;
  OpenSet open(n);
  g.cost_[start] = 0.0;
  open.emplace(0.0, start);
  while (!open.empty()) {
    const auto [c, i] = open.pop();
    const int cx = i % g.nx_, cy = i / g.nx_;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (!dx && !dy) continue;
        const int x = cx + dx, y = cy + dy;
        if (x < 0 || y < 0 || x >= g.nx_ || y >= g.ny_) continue;
        const int j = y * g.nx_ + x;
        if (g.blocked_[j]) continue;
        // No corner cutting past a blocked cell.
        if (dx && dy && (g.blocked_[cy * g.nx_ + x] || g.blocked_[y * g.nx_ + cx])) continue;
        const double nc = c + (dx && dy ? diag : g.res_) * step_factor[j];
        if (nc < g.cost_[j]) {
          g.cost_[j] = nc;
          g.parent_[j] = i;
          open.emplace(nc, j);
        }
      }
  }
  return g;
}

int CostToGo::index(const Eigen::Vector3d& p) const {
  const int cx = static_cast<int>(std::floor((p.x() - origin_.x()) / res_));
  const int cy = static_cast<int>(std::floor((p.y() - origin_.y()) / res_));
  if (cx < 0 || cy < 0 || cx >= nx_ || cy >= ny_) return -1;
  return cy * nx_ + cx;
}

Eigen::Vector2d CostToGo::centre(int i) const {
  return origin_ + res_ * Eigen::Vector2d(i % nx_ + 0.5, i / nx_ + 0.5);
}

int CostToGo::best_reached_neighbour(int i) const {
  const int cx = i % nx_, cy = i / nx_;
  int best = -1;
  double best_cost = kInf;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const int x = cx + dx, y = cy + dy;
      if ((!dx && !dy) || x < 0 || y < 0 || x >= nx_ || y >= ny_) continue;
      const int j = y * nx_ + x;
      const double c = cost_[j] + std::hypot(dx, dy) * res_;
      if (c < best_cost) best_cost = c, best = j;
    }
  return best;
}

std::optional<double> CostToGo::at(const Eigen::Vector3d& p) const {
  const int i = index(p);
  if (i < 0) return std::nullopt;
  if (std::isfinite(cost_[i])) return cost_[i];
  const int j = best_reached_neighbour(i);
  if (j < 0) return std::nullopt;
  return cost_[j] + (centre(j) - centre(i)).norm();
}

std::optional<Eigen::Vector3d> CostToGo::along_path(const Eigen::Vector3d& p, double length) const {
  int i = index(p);
  if (i < 0) return std::nullopt;
  if (!std::isfinite(cost_[i])) i = best_reached_neighbour(i);
  if (i < 0) return std::nullopt;
  // Metres along cell centres (the costs are clearance-weighted, not lengths).
  double walked = 0.0;
  while (parent_[i] >= 0 && walked < length) {
    walked += (centre(parent_[i]) - centre(i)).norm();
    i = parent_[i];
  }
  const Eigen::Vector2d c = centre(i);
  return Eigen::Vector3d(c.x(), c.y(), p.z());
}

bool CostToGo::blocked(const Eigen::Vector3d& p) const {
  const int i = index(p);
  return i >= 0 && blocked_[i];
}

int CostToGo::n_blocked() const { return static_cast<int>(std::count(blocked_.begin(), blocked_.end(), 1)); }

}  // namespace augplan::explore
