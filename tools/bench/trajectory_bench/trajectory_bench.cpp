// trajectory_bench — medians of the Richter QP solve and of loco local plans (issue 6 targets:
// QP 10 segments <= 100 us, 100 segments <= 3 ms; loco 3 segments <= 5 ms).
//   trajectory_bench [--repeats N]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "augplan/map_query.hpp"
#include "augplan/trajectory/extrema.hpp"
#include "augplan/trajectory/global_planning.hpp"
#include "augplan/trajectory/local_planning.hpp"
#include "augplan/trajectory/min_derivative.hpp"
#include "augplan/trajectory/segment_times.hpp"

using namespace augplan;
using namespace augplan::trajectory;

namespace {

/// Spheres; exact distance to the nearest one and its gradient.
class Spheres final : public MapQuery {
 public:
  explicit Spheres(std::vector<Eigen::Vector4d> s) : s_(std::move(s)) {}
  std::string backend() const override { return "spheres"; }
  double resolution() const override { return 0.1; }
  Eigen::AlignedBox3d bounds() const override { return {Eigen::Vector3d(-1, -5, -1), Eigen::Vector3d(11, 5, 4)}; }
  VoxelState state(const Eigen::Vector3d& p) const override {
    return distance(p)->distance < 0 ? VoxelState::Occupied : VoxelState::Free;
  }
  std::optional<DistanceSample> distance(const Eigen::Vector3d& p) const override {
    DistanceSample best;
    best.distance = 1e9;
    for (const auto& s : s_) {
      const Eigen::Vector3d r = p - s.head<3>();
      const double d = r.norm() - s[3];
      if (d < best.distance) best = {d, r.normalized()};
    }
    return best;
  }

 private:
  std::vector<Eigen::Vector4d> s_;
};

/// The same distances sampled on a 10 cm voxel grid, trilinear with the analytic gradient of
/// the interpolant: the access pattern of a real ESDF.
class GridEsdf final : public MapQuery {
 public:
  explicit GridEsdf(const MapQuery& truth, double res = 0.1) : res_(res), box_(truth.bounds()) {
    const Eigen::Vector3d size = box_.sizes() / res_;
    for (int a = 0; a < 3; ++a) n_[a] = static_cast<int>(std::ceil(size[a])) + 1;
    d_.resize(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2]);
    for (int z = 0; z < n_[2]; ++z)
      for (int y = 0; y < n_[1]; ++y)
        for (int x = 0; x < n_[0]; ++x)
          d_[index(x, y, z)] = static_cast<float>(truth.distance(box_.min() + res_ * Eigen::Vector3d(x, y, z))->distance);
  }
  std::string backend() const override { return "grid"; }
  double resolution() const override { return res_; }
  Eigen::AlignedBox3d bounds() const override { return box_; }
  VoxelState state(const Eigen::Vector3d& p) const override {
    const auto d = distance(p);
    return !d ? VoxelState::Unknown : d->distance < 0 ? VoxelState::Occupied : VoxelState::Free;
  }
  std::optional<DistanceSample> distance(const Eigen::Vector3d& p) const override {
    const Eigen::Vector3d g = (p - box_.min()) / res_;
    int i[3];
    double f[3];
    for (int a = 0; a < 3; ++a) {
      i[a] = static_cast<int>(std::floor(g[a]));
      if (i[a] < 0 || i[a] >= n_[a] - 1) return std::nullopt;
      f[a] = g[a] - i[a];
    }
    double c[2][2][2];
    for (int dz = 0; dz < 2; ++dz)
      for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx) c[dx][dy][dz] = d_[index(i[0] + dx, i[1] + dy, i[2] + dz)];
    auto lerp = [](double a, double b, double t) { return a + (b - a) * t; };
    double cx[2][2], gx[2][2];
    for (int dy = 0; dy < 2; ++dy)
      for (int dz = 0; dz < 2; ++dz) {
        cx[dy][dz] = lerp(c[0][dy][dz], c[1][dy][dz], f[0]);
        gx[dy][dz] = c[1][dy][dz] - c[0][dy][dz];
      }
    DistanceSample s;
    const double c0 = lerp(cx[0][0], cx[1][0], f[1]), c1 = lerp(cx[0][1], cx[1][1], f[1]);
    s.distance = lerp(c0, c1, f[2]);
    s.gradient.x() = lerp(lerp(gx[0][0], gx[1][0], f[1]), lerp(gx[0][1], gx[1][1], f[1]), f[2]) / res_;
    s.gradient.y() = lerp(cx[1][0] - cx[0][0], cx[1][1] - cx[0][1], f[2]) / res_;
    s.gradient.z() = (c1 - c0) / res_;
    return s;
  }

 private:
  std::size_t index(int x, int y, int z) const { return (static_cast<std::size_t>(z) * n_[1] + y) * n_[0] + x; }
  double res_;
  Eigen::AlignedBox3d box_;
  int n_[3];
  std::vector<float> d_;
};

double median_us(int repeats, const std::function<void()>& f) {
  std::vector<double> t;
  f();  // warm-up
  for (int i = 0; i < repeats; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    t.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  std::nth_element(t.begin(), t.begin() + t.size() / 2, t.end());
  return t[t.size() / 2];
}

std::vector<Eigen::Vector3d> waypoints(int segments) {
  std::vector<Eigen::Vector3d> w;
  for (int i = 0; i <= segments; ++i) w.emplace_back(0.8 * i, std::sin(0.9 * i), 1.0 + 0.3 * std::cos(1.3 * i));
  return w;
}

volatile double g_sink = 0.0;  // keeps results alive

}  // namespace

int main(int argc, char** argv) {
  int repeats = 2000;
  for (int i = 1; i < argc; ++i)
    if (!std::strcmp(argv[i], "--repeats") && i + 1 < argc) repeats = std::max(3, std::atoi(argv[++i]));

  std::printf("%-52s %12s %8s\n", "case", "median_us", "target");
  auto row = [](const char* name, double us, const char* target) { std::printf("%-52s %12.1f %8s\n", name, us, target); };

  for (const int n : {10, 100}) {
    const auto w = waypoints(n);
    std::vector<Vertex> v;
    v.push_back(Vertex::rest(w.front(), 5));
    for (int i = 1; i < n; ++i) v.push_back(Vertex::waypoint(w[i]));
    v.push_back(Vertex::rest(w.back(), 5));
    const auto times = estimate_segment_times(w, 2.0, 2.0, TimeHeuristic::Ramp);
    const double us = median_us(n == 10 ? repeats : repeats / 10, [&] {
      const MinDerivativeSolution s = solve_min_derivative(v, times);
      g_sink = g_sink + s.cost;
    });
    row(n == 10 ? "richter QP, min snap, 3-D, 10 segments" : "richter QP, min snap, 3-D, 100 segments", us,
        n == 10 ? "100" : "3000");
    if (n == 10) {
      const auto segs = solve_min_derivative(v, times).segments;
      row("exact max speed + accel (roots), 10 segments",
          median_us(repeats / 4, [&] { g_sink = g_sink + time_scale_for_limits(segs, 2.0, 2.0); }), "-");
      RichterOptions o;
      o.v_max = o.a_max = 2.0;
      row("plan_richter (times, limits, no map), 10 segments",
          median_us(repeats / 4, [&] { g_sink = g_sink + plan_richter(w, o, nullptr).cost; }), "-");
    }
  }

  // loco, 3 segments, 6 m through a field of spheres that blocks the straight line.
  const Spheres spheres({{3.0, 0.15, 1.0, 0.6}, {5.0, 1.5, 1.0, 0.5}, {1.5, -1.2, 1.2, 0.4}});
  const GridEsdf grid(spheres);
  LocalPlanRequest q;
  q.start_position = {0, 0, 1};
  q.goal_position = {6, 0, 1};
  const LocoOptions opts;
  for (const MapQuery* map : {static_cast<const MapQuery*>(&spheres), static_cast<const MapQuery*>(&grid)}) {
    const LocalPlanResult r = plan_local_trajectory(*map, q, opts);
    const double us = median_us(std::max(3, repeats / 20), [&] {
      g_sink = g_sink + plan_local_trajectory(*map, q, opts).cost_after;
    });
    const std::string name = std::string("loco local plan, 3 segments, ") +
                             (map == &grid ? "10 cm grid ESDF" : "analytic ESDF");
    row(name.c_str(), us, "5000");
    std::printf("    status %s, J %.3f -> %.3f, %d evaluations\n", to_string(r.status), r.cost_before, r.cost_after,
                r.iterations);
  }
  return 0;
}
