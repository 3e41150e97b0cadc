// Free space at flight height; see clearance_grid.hpp.
#include "clearance_grid.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <stdexcept>

namespace augplan::eval_planning {

ClearanceGrid ClearanceGrid::from_world(const WorldModel& world, const ClearanceGridOptions& o) {
  if (!(o.resolution > 0) || !std::isfinite(o.resolution))
    throw std::invalid_argument("clearance grid: resolution must be > 0 m");
  if (!std::isfinite(o.height) || !(o.band >= 0) || !std::isfinite(o.band))
    throw std::invalid_argument("clearance grid: height and band must be finite (band >= 0)");
  const Eigen::AlignedBox3d b = world.bounds();
  ClearanceGrid g;
  g.res_ = o.resolution;
  g.height_ = o.height;
  g.origin_ = b.min().head<2>();
  const double cx = std::ceil((b.max().x() - b.min().x()) / g.res_), cy = std::ceil((b.max().y() - b.min().y()) / g.res_);
  if (!(cx * cy <= 5e7)) throw std::invalid_argument("clearance grid: more than 50 million cells (world too large for the resolution)");
  g.nx_ = std::max(1, static_cast<int>(cx));
  g.ny_ = std::max(1, static_cast<int>(cy));
  g.clearance_.resize(static_cast<std::size_t>(g.nx_) * g.ny_);
  for (int i = 0; i < g.nx_ * g.ny_; ++i) {
    const Eigen::Vector2d c = g.centre(i);
    double d = world.signed_distance({c.x(), c.y(), o.height});
    if (o.band > 0)
      for (double dz : {-o.band, o.band}) d = std::min(d, world.signed_distance({c.x(), c.y(), o.height + dz}));
    g.clearance_[i] = static_cast<float>(d);
  }
  return g;
}

int ClearanceGrid::index(const Eigen::Vector2d& p) const {
  const double fx = std::floor((p.x() - origin_.x()) / res_), fy = std::floor((p.y() - origin_.y()) / res_);
  if (!(fx >= 0 && fy >= 0 && fx < nx_ && fy < ny_)) return -1;
  return static_cast<int>(fy) * nx_ + static_cast<int>(fx);
}

Eigen::Vector2d ClearanceGrid::centre(int cell) const {
  return origin_ + res_ * Eigen::Vector2d(cell % nx_ + 0.5, cell / nx_ + 0.5);
}

std::vector<double> ClearanceGrid::geodesic_from(const Eigen::Vector2d& from, double radius) const {
  std::vector<double> dist(clearance_.size(), kUnreached);
  const int s = index(from);
  if (s < 0 || !(clearance_[s] > radius)) return dist;
  const auto free = [&](int x, int y) { return x >= 0 && y >= 0 && x < nx_ && y < ny_ && clearance_[y * nx_ + x] > radius; };
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[s] = 0.0;
  open.emplace(0.0, s);
  const double diag = std::sqrt(2.0) * res_;
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > dist[i]) continue;
    const int x = i % nx_, y = i / nx_;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if ((!dx && !dy) || !free(x + dx, y + dy)) continue;
        if (dx && dy && (!free(x + dx, y) || !free(x, y + dy))) continue;  // no corner cutting
        const int j = (y + dy) * nx_ + x + dx;
        const double nd = d + (dx && dy ? diag : res_);
        if (nd < dist[j]) {
          dist[j] = nd;
          open.emplace(nd, j);
        }
      }
  }
  return dist;
}

std::optional<double> ClearanceGrid::geodesic(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double radius) const {
  const int j = index(b);
  if (j < 0) return std::nullopt;
  const auto dist = geodesic_from(a, radius);
  if (!std::isfinite(dist[j])) return std::nullopt;
  // Cell centres to the exact end points.
  return dist[j] + (centre(index(a)) - a).norm() + (centre(j) - b).norm();
}

int ClearanceGrid::components(double radius, std::vector<int>& label) const {
  label.assign(clearance_.size(), -1);
  int n = 0;
  std::vector<int> stack;
  for (int s = 0; s < static_cast<int>(clearance_.size()); ++s) {
    if (label[s] >= 0 || !(clearance_[s] > radius)) continue;
    label[s] = n;
    stack.push_back(s);
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      const int x = i % nx_, y = i / nx_;
      for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        const int u = x + dx, v = y + dy;
        if (u < 0 || v < 0 || u >= nx_ || v >= ny_) continue;
        const int j = v * nx_ + u;
        if (label[j] >= 0 || !(clearance_[j] > radius)) continue;
        label[j] = n;
        stack.push_back(j);
      }
    }
    ++n;
  }
  return n;
}

}  // namespace augplan::eval_planning
