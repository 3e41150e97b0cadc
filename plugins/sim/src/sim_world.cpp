// SimWorld: Embree scenes for ray casting (triangles + analytic cylinders) and for nearest-
// solid queries (one user primitive per object, bounded by its AABB).
// The scenes are built in sim_world_bvh.cpp and queried for distances in sim_world_distance.cpp
// (sim_world_impl.hpp); this file holds the public calls.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "augplan/sim/sim_world.hpp"
#include "sim_world_impl.hpp"

namespace augplan::sim {
using namespace world_detail;

namespace {

/// Throws std::invalid_argument unless the origin and direction are within kMaxRayOrigin and
/// kMaxRayDirection (sim_world_impl.hpp).
void check_ray(const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  if ((o.array().abs() <= kMaxRayOrigin).all() && (d.array().abs() <= kMaxRayDirection).all()) return;
  const Eigen::IOFormat row(Eigen::StreamPrecision, Eigen::DontAlignCols, ", ", ", ");
  std::ostringstream s;
  s << "ray cast with origin (" << o.transpose().format(row) << ") and direction (" << d.transpose().format(row)
    << "): expected a finite origin within " << kMaxRayOrigin << " m of the world origin and a finite direction "
    << "(components within " << kMaxRayDirection << "); a pose or camera far outside any world reached the ray caster";
  throw std::invalid_argument(s.str());
}

}  // namespace

SimWorld::SimWorld(Scene scene) : impl_(std::make_unique<Impl>()) {
  impl_->scene = std::move(scene);
  impl_->build();
}

SimWorld::~SimWorld() = default;

std::string SimWorld::name() const { return impl_->scene.name; }
Eigen::AlignedBox3d SimWorld::bounds() const { return impl_->bounds; }
const Scene& SimWorld::scene() const { return impl_->scene; }

double SimWorld::signed_distance(const Eigen::Vector3d& p) const {
  return impl_->query(p, kInf);
}

bool SimWorld::is_occupied(const Eigen::Vector3d& p) const {
  // Only solids whose boxes contain p matter.
  return impl_->query(p, kInsideRadius) < 0.0;
}

template <int P, typename RayHitP>
void intersect_packets(const SimWorld::Impl& impl, RTCIntersectContext& ctx, const SimWorld::BatchRay* rays,
                       SimWorld::BatchHit* hits, int n) {
  using BatchHit = SimWorld::BatchHit;
  using BatchRay = SimWorld::BatchRay;
  constexpr auto kNoObject = SimWorld::kNoObject;
  for (int start = 0; start < n; start += P) {
    const int m = std::min(P, n - start);
    alignas(4 * P) int valid[P];
    alignas(4 * P) RayHitP rh;
    bool ok = true;  // one branch per packet; the comparisons are false for NaN
    for (int i = 0; i < P; ++i) {
      const BatchRay& r = rays[start + std::min(i, m - 1)];
      ok &= (std::abs(r.ox) <= kMaxRayOrigin) & (std::abs(r.oy) <= kMaxRayOrigin) & (std::abs(r.oz) <= kMaxRayOrigin) &
            (std::abs(r.dx) <= kMaxRayDirection) & (std::abs(r.dy) <= kMaxRayDirection) &
            (std::abs(r.dz) <= kMaxRayDirection) & (r.tfar >= 0);
      valid[i] = i < m ? -1 : 0;
      rh.ray.org_x[i] = r.ox;
      rh.ray.org_y[i] = r.oy;
      rh.ray.org_z[i] = r.oz;
      rh.ray.dir_x[i] = r.dx;
      rh.ray.dir_y[i] = r.dy;
      rh.ray.dir_z[i] = r.dz;
      rh.ray.tnear[i] = 0.f;
      rh.ray.tfar[i] = r.tfar;
      rh.ray.time[i] = 0.f;
      rh.ray.mask[i] = 0xffffffffu;
      rh.ray.id[i] = 0;
      rh.ray.flags[i] = 0;
      rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
    }
    if (!ok) {
      for (int i = 0; i < m; ++i) {
        const BatchRay& r = rays[start + i];
        if (!(r.tfar >= 0))
          throw std::invalid_argument("ray cast with tfar " + std::to_string(r.tfar) + ": expected >= 0");
        check_ray(Eigen::Vector3f(r.ox, r.oy, r.oz).cast<double>(), Eigen::Vector3f(r.dx, r.dy, r.dz).cast<double>());
      }
    }
    if constexpr (P == 16) rtcIntersect16(valid, impl.ray_scene, &ctx, &rh);
    else rtcIntersect8(valid, impl.ray_scene, &ctx, &rh);
    for (int i = 0; i < m; ++i) {
      BatchHit& h = hits[start + i];
      const unsigned g = rh.hit.geomID[i];
      if (g == RTC_INVALID_GEOMETRY_ID) {
        h.t = kInfF;
        h.object = kNoObject;
        h.nx = h.ny = h.nz = 0.f;
        continue;
      }
      h.t = rh.ray.tfar[i];
      h.object = g == impl.tri_geom ? impl.tri_object[rh.hit.primID[i]]
                                      : impl.cyl_object[rh.hit.primID[i]];
      float nx = rh.hit.Ng_x[i], ny = rh.hit.Ng_y[i], nz = rh.hit.Ng_z[i];
      const float len = std::sqrt(nx * nx + ny * ny + nz * nz);
      const float dot = nx * rh.ray.dir_x[i] + ny * rh.ray.dir_y[i] + nz * rh.ray.dir_z[i];
      const float s = (dot > 0 ? -1.f : 1.f) / (len > 0 ? len : 1.f);
      h.nx = nx * s;
      h.ny = ny * s;
      h.nz = nz * s;
    }
  }
}

void SimWorld::intersect(const BatchRay* rays, BatchHit* hits, int n, bool coherent) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  ctx.flags = coherent ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
  // Camera rows go in packets of 16: a 320x240 frame took 0.7 ms less than with 8 (the main job,
  // AVX-512 host). Single rays (raycast(): lidar, viewpoints, the judge) stay in packets of 8,
  // 8 % faster for the lidar than 16. Embree's 16- and 8-wide kernels can round a hit distance
  // differently in the last bit.
  if (coherent) intersect_packets<16, RTCRayHit16>(*impl_, ctx, rays, hits, n);
  else intersect_packets<8, RTCRayHit8>(*impl_, ctx, rays, hits, n);
}

Bgr SimWorld::albedo(std::uint32_t object, const Eigen::Vector3d& p,
                     const Eigen::Vector3d& n) const {
  const Object& o = impl_->scene.objects[object];
  if (o.appearance.pattern == Pattern::Paint) return o.appearance.color;
  double s = 0, t = 0;
  if (o.kind == ShapeKind::Mesh) {
    // Tri-planar: project on the plane most facing the normal.
    int axis;
    n.cwiseAbs().maxCoeff(&axis);
    s = p[(axis + 1) % 3];
    t = p[(axis + 2) % 3];
    if (axis == 1) std::swap(s, t);  // keep x before z on y-facing walls
  } else {
    const Eigen::Vector3d pl = impl_->T_object_world[object] * p;
    const Eigen::Vector3d nl = o.T_world_object.linear().transpose() * n;
    if (o.kind == ShapeKind::Cylinder && std::abs(nl.z()) < 0.5) {
      s = std::atan2(pl.y(), pl.x()) * o.radius;
      t = pl.z() + o.half_height;
    } else {
      const Eigen::Vector3d h = o.kind == ShapeKind::Box ? o.half_extents
                                                         : Eigen::Vector3d(o.radius, o.radius, o.half_height);
      const Eigen::Vector3d q = pl + h;  // from the object's corner
      int axis;
      nl.cwiseAbs().maxCoeff(&axis);
      if (axis == 0) { s = q.y(); t = q.z(); }
      else if (axis == 1) { s = q.x(); t = q.z(); }
      else { s = q.x(); t = q.y(); }
    }
  }
  return evaluate(o.appearance, s, t);
}

std::optional<RayHit> SimWorld::raycast(const Eigen::Vector3d& origin,
                                        const Eigen::Vector3d& direction, double max_range) const {
  check_ray(origin, direction);  // before normalising: an infinite direction would become NaN
  const double len = direction.norm();
  if (!(len > 0) || !(max_range > 0)) return std::nullopt;
  const Eigen::Vector3d d = direction / len;
  BatchRay r{static_cast<float>(origin.x()), static_cast<float>(origin.y()),
             static_cast<float>(origin.z()), static_cast<float>(d.x()),
             static_cast<float>(d.y()), static_cast<float>(d.z()),
             static_cast<float>(std::min(max_range, 1e30))};
  BatchHit h;
  intersect(&r, &h, 1, false);
  if (h.object == kNoObject) return std::nullopt;
  RayHit out;
  out.distance = h.t;
  out.point = origin + h.t * d;
  out.normal = Eigen::Vector3d(h.nx, h.ny, h.nz);
  out.object_id = h.object;
  out.material = impl_->scene.objects[h.object].material;
  out.albedo = albedo(h.object, out.point, out.normal);
  return out;
}

}  // namespace augplan::sim
