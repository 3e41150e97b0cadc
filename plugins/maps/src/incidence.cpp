// augplan maps — per-pixel incidence cosines from a depth image (see incidence.hpp).
#include "incidence.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace augplan::maps {

void incidence_cosines(const float* depth, int W, int H, double fx, double fy, double cx, double cy,
                       const IncidenceOptions& o, std::vector<float>& out) {
  out.assign(static_cast<std::size_t>(W) * H, 1.0f);
  const int s = std::max(1, o.step);
  const float edge = o.edge_per_px * static_cast<float>(s);
  const float ifx = static_cast<float>(1.0 / fx), ify = static_cast<float>(1.0 / fy);
  const float fcx = static_cast<float>(cx), fcy = static_cast<float>(cy);
  auto point = [&](int u, int v, float z) {
    return Eigen::Vector3f((float(u) - fcx) * ifx * z, (float(v) - fcy) * ify * z, z);
  };
  // The neighbour's back-projected point, unless it is outside, invalid or across a depth edge.
  auto neighbour = [&](int u, int v, float z, Eigen::Vector3f& q) {
    if (u < 0 || v < 0 || u >= W || v >= H) return false;
    const float n = depth[static_cast<std::size_t>(v) * W + u];
    if (!(n > 0 && std::isfinite(n) && std::abs(n - z) <= edge * z)) return false;
    q = point(u, v, n);
    return true;
  };
  // Tangent along one image axis: central difference, or the side that is not across an edge.
  auto tangent = [&](int u, int v, float z, int du, int dv, Eigen::Vector3f& t) {
    Eigen::Vector3f a, b;
    const bool fwd = neighbour(u + du, v + dv, z, a), bwd = neighbour(u - du, v - dv, z, b);
    if (!fwd && !bwd) return false;
    if (!fwd) a = point(u, v, z);
    if (!bwd) b = point(u, v, z);
    t = a - b;
    return true;
  };
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const float z = depth[static_cast<std::size_t>(v) * W + u];
      if (!(z > 0) || !std::isfinite(z)) continue;
      Eigen::Vector3f tu, tv;
      if (!tangent(u, v, z, s, 0, tu) || !tangent(u, v, z, 0, s, tv)) continue;
      const Eigen::Vector3f n = tu.cross(tv);
      const Eigen::Vector3f p = point(u, v, z);
      const float nn = n.norm() * p.norm();
      if (!(nn > 0)) continue;
      out[static_cast<std::size_t>(v) * W + u] = std::clamp(std::abs(n.dot(p)) / nn, o.min_cosine, 1.0f);
    }
}

}  // namespace augplan::maps
