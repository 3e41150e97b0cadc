// SimWorld: Embree scenes for ray casting (triangles + analytic cylinders) and for nearest-
// solid queries (one user primitive per object, bounded by its AABB).
#include <embree3/rtcore.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "augplan/sim/sim_world.hpp"

namespace augplan::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr float kInfF = std::numeric_limits<float>::infinity();

// Embree asserts (aborts the process) on a ray whose origin or direction is NaN or beyond
// ~1.8e18. Worlds and poses are checked to kMaxCoordinate (1e5 m) where they are read; a ray
// past these limits is a bug upstream and is refused with an exception instead.
constexpr double kMaxRayOrigin = 1e6;      // m
constexpr double kMaxRayDirection = 1e12;  // batch directions need not be unit (camera z = 1)

/// Throws std::invalid_argument unless the origin and direction are within the limits above.
void check_ray(const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  if ((o.array().abs() <= kMaxRayOrigin).all() && (d.array().abs() <= kMaxRayDirection).all()) return;
  const Eigen::IOFormat row(Eigen::StreamPrecision, Eigen::DontAlignCols, ", ", ", ");
  std::ostringstream s;
  s << "ray cast with origin (" << o.transpose().format(row) << ") and direction (" << d.transpose().format(row)
    << "): expected a finite origin within " << kMaxRayOrigin << " m of the world origin and a finite direction "
    << "(components within " << kMaxRayDirection << "); a pose or camera far outside any world reached the ray caster";
  throw std::invalid_argument(s.str());
}

double box_sdf(const Eigen::Vector3d& p, const Eigen::Vector3d& h) {
  const Eigen::Vector3d q = p.cwiseAbs() - h;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

double cylinder_sdf(const Eigen::Vector3d& p, double r, double hh) {
  const double dx = std::hypot(p.x(), p.y()) - r;
  const double dz = std::abs(p.z()) - hh;
  return std::min(std::max(dx, dz), 0.0) + std::hypot(std::max(dx, 0.0), std::max(dz, 0.0));
}

/// Closest point on triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
Eigen::Vector3d closest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                    const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

/// Ray/cylinder in the cylinder's frame: smallest t in (tnear, tfar), with the local normal.
bool intersect_cylinder(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double r, double hh,
                        double tnear, double tfar, double& t_out, Eigen::Vector3d& n_out) {
  bool found = false;
  double best = tfar;
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a > 0) {
    const double b = o.x() * d.x() + o.y() * d.y();
    const double c = o.x() * o.x() + o.y() * o.y() - r * r;
    const double disc = b * b - a * c;
    if (disc >= 0) {
      const double sq = std::sqrt(disc);
      for (double t : {(-b - sq) / a, (-b + sq) / a}) {
        if (t > tnear && t < best && std::abs(o.z() + t * d.z()) <= hh) {
          best = t;
          n_out = Eigen::Vector3d(o.x() + t * d.x(), o.y() + t * d.y(), 0.0) / r;
          found = true;
        }
      }
    }
  }
  if (d.z() != 0) {
    for (double zc : {-hh, hh}) {
      const double t = (zc - o.z()) / d.z();
      if (t > tnear && t < best) {
        const double x = o.x() + t * d.x(), y = o.y() + t * d.y();
        if (x * x + y * y <= r * r) {
          best = t;
          n_out = Eigen::Vector3d(0, 0, zc > 0 ? 1.0 : -1.0);
          found = true;
        }
      }
    }
  }
  t_out = best;
  return found;
}

/// Separate Embree scene of one mesh object: nearest triangle and inside tests.
struct MeshIndex {
  RTCScene scene = nullptr;
  const TriangleMesh* mesh = nullptr;
};

struct NearestTriangleQuery {
  const TriangleMesh* mesh;
  Eigen::Vector3d p;
  double best = kInf;
};

bool nearest_triangle_cb(RTCPointQueryFunctionArguments* args) {
  auto* q = static_cast<NearestTriangleQuery*>(args->userPtr);
  const Eigen::Vector3i& tri = q->mesh->triangles[args->primID];
  const auto& V = q->mesh->vertices;
  const Eigen::Vector3d c = closest_on_triangle(q->p, V[tri[0]].cast<double>(),
                                                V[tri[1]].cast<double>(), V[tri[2]].cast<double>());
  const double d = (c - q->p).norm();
  if (d < q->best) {
    q->best = d;
    args->query->radius = static_cast<float>(d);
    return true;
  }
  return false;
}

}  // namespace

struct SimWorld::Impl {
  Scene scene;
  Eigen::AlignedBox3d bounds;
  RTCDevice device = nullptr;
  RTCScene ray_scene = nullptr;
  RTCScene object_scene = nullptr;  // one user primitive per object, for distance queries
  unsigned tri_geom = RTC_INVALID_GEOMETRY_ID;
  unsigned cyl_geom = RTC_INVALID_GEOMETRY_ID;
  std::vector<std::uint32_t> tri_object;  // ray-scene triangle -> object
  std::vector<std::uint32_t> cyl_object;  // ray-scene cylinder -> object
  std::vector<MeshIndex> mesh_index;      // per object (scene only for meshes)
  std::vector<Eigen::AlignedBox3d> object_bounds;
  std::vector<Eigen::Isometry3d> T_object_world;  // cached inverses, per object

  ~Impl() {
    for (auto& m : mesh_index)
      if (m.scene) rtcReleaseScene(m.scene);
    if (object_scene) rtcReleaseScene(object_scene);
    if (ray_scene) rtcReleaseScene(ray_scene);
    if (device) rtcReleaseDevice(device);
  }

  void build();
  double query(const Eigen::Vector3d& p, double radius) const;
  double mesh_signed_distance(std::uint32_t obj, const Eigen::Vector3d& p, double radius) const;
  bool inside_mesh(std::uint32_t obj, const Eigen::Vector3d& p) const;
};

namespace {

void cylinder_bounds_cb(const RTCBoundsFunctionArguments* args) {
  const auto* impl = static_cast<const SimWorld::Impl*>(args->geometryUserPtr);
  const auto& b = impl->object_bounds[impl->cyl_object[args->primID]];
  *args->bounds_o = {static_cast<float>(b.min().x()), static_cast<float>(b.min().y()),
                     static_cast<float>(b.min().z()), 0.f,
                     static_cast<float>(b.max().x()), static_cast<float>(b.max().y()),
                     static_cast<float>(b.max().z()), 0.f};
}

void object_bounds_cb(const RTCBoundsFunctionArguments* args) {
  const auto* impl = static_cast<const SimWorld::Impl*>(args->geometryUserPtr);
  const auto& b = impl->object_bounds[args->primID];
  *args->bounds_o = {static_cast<float>(b.min().x()), static_cast<float>(b.min().y()),
                     static_cast<float>(b.min().z()), 0.f,
                     static_cast<float>(b.max().x()), static_cast<float>(b.max().y()),
                     static_cast<float>(b.max().z()), 0.f};
}

void cylinder_intersect_cb(const RTCIntersectFunctionNArguments* args) {
  const auto* impl = static_cast<const SimWorld::Impl*>(args->geometryUserPtr);
  const Object& obj = impl->scene.objects[impl->cyl_object[args->primID]];
  const Eigen::Matrix3d Rt = obj.T_world_object.linear().transpose();
  const Eigen::Vector3d c = obj.T_world_object.translation();
  RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, args->N);
  RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, args->N);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] == 0) continue;
    const Eigen::Vector3d o(RTCRayN_org_x(ray, args->N, i), RTCRayN_org_y(ray, args->N, i),
                            RTCRayN_org_z(ray, args->N, i));
    const Eigen::Vector3d d(RTCRayN_dir_x(ray, args->N, i), RTCRayN_dir_y(ray, args->N, i),
                            RTCRayN_dir_z(ray, args->N, i));
    double t;
    Eigen::Vector3d n;
    if (!intersect_cylinder(Rt * (o - c), Rt * d, obj.radius, obj.half_height,
                            RTCRayN_tnear(ray, args->N, i), RTCRayN_tfar(ray, args->N, i), t, n))
      continue;
    const Eigen::Vector3d nw = obj.T_world_object.linear() * n;
    RTCRayN_tfar(ray, args->N, i) = static_cast<float>(t);
    RTCHitN_Ng_x(hit, args->N, i) = static_cast<float>(nw.x());
    RTCHitN_Ng_y(hit, args->N, i) = static_cast<float>(nw.y());
    RTCHitN_Ng_z(hit, args->N, i) = static_cast<float>(nw.z());
    RTCHitN_u(hit, args->N, i) = 0.f;
    RTCHitN_v(hit, args->N, i) = 0.f;
    RTCHitN_primID(hit, args->N, i) = args->primID;
    RTCHitN_geomID(hit, args->N, i) = args->geomID;
    RTCHitN_instID(hit, args->N, i, 0) = args->context->instID[0];
  }
}

void cylinder_occluded_cb(const RTCOccludedFunctionNArguments* args) {
  const auto* impl = static_cast<const SimWorld::Impl*>(args->geometryUserPtr);
  const Object& obj = impl->scene.objects[impl->cyl_object[args->primID]];
  const Eigen::Matrix3d Rt = obj.T_world_object.linear().transpose();
  const Eigen::Vector3d c = obj.T_world_object.translation();
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] == 0) continue;
    const Eigen::Vector3d o(RTCRayN_org_x(args->ray, args->N, i), RTCRayN_org_y(args->ray, args->N, i),
                            RTCRayN_org_z(args->ray, args->N, i));
    const Eigen::Vector3d d(RTCRayN_dir_x(args->ray, args->N, i), RTCRayN_dir_y(args->ray, args->N, i),
                            RTCRayN_dir_z(args->ray, args->N, i));
    double t;
    Eigen::Vector3d n;
    if (intersect_cylinder(Rt * (o - c), Rt * d, obj.radius, obj.half_height,
                           RTCRayN_tnear(args->ray, args->N, i), RTCRayN_tfar(args->ray, args->N, i),
                           t, n))
      RTCRayN_tfar(args->ray, args->N, i) = -kInfF;
  }
}

/// State of one nearest-solid query over the object scene.
struct ObjectQuery {
  const SimWorld::Impl* impl;
  Eigen::Vector3d p;
  double best;                          // min signed distance so far (analytic solids)
  std::vector<std::uint32_t>* meshes;   // mesh objects within reach, evaluated afterwards
};

constexpr float kInsideRadius = 1e-6f;

bool object_query_cb(RTCPointQueryFunctionArguments* args) {
  auto* q = static_cast<ObjectQuery*>(args->userPtr);
  const Object& obj = q->impl->scene.objects[args->primID];
  double d;
  switch (obj.kind) {
    case ShapeKind::Box:
      d = box_sdf(q->impl->T_object_world[args->primID] * q->p, obj.half_extents);
      break;
    case ShapeKind::Cylinder:
      d = cylinder_sdf(q->impl->T_object_world[args->primID] * q->p, obj.radius, obj.half_height);
      break;
    default:
      q->meshes->push_back(args->primID);
      return false;
  }
  if (d >= q->best) return false;
  q->best = d;
  // Inside a solid only other solids containing p can lower the minimum: their boxes
  // contain p, so a tiny radius keeps them in the search.
  args->query->radius = std::min(args->query->radius,
                                 d > 0 ? static_cast<float>(d) : kInsideRadius);
  return true;
}

RTCScene mesh_scene(RTCDevice device, const TriangleMesh& mesh) {
  RTCScene s = rtcNewScene(device);
  RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0,
                                                        RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                        mesh.vertices.size()));
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    for (int k = 0; k < 3; ++k) v[3 * i + k] = mesh.vertices[i][k];
  auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0,
                                                             RTC_FORMAT_UINT3, 3 * sizeof(unsigned),
                                                             mesh.triangles.size()));
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
    for (int k = 0; k < 3; ++k) idx[3 * i + k] = static_cast<unsigned>(mesh.triangles[i][k]);
  rtcCommitGeometry(g);
  rtcAttachGeometry(s, g);
  rtcReleaseGeometry(g);
  rtcCommitScene(s);
  return s;
}

void check_device(RTCDevice device, const char* what) {
  const RTCError e = rtcGetDeviceError(device);
  if (e != RTC_ERROR_NONE)
    throw std::runtime_error(std::string("Embree error ") + std::to_string(static_cast<int>(e)) +
                             " while " + what);
}

}  // namespace

void SimWorld::Impl::build() {
  // One builder thread: the BVH (and so tie-breaking between coincident surfaces) is then
  // the same on every run.
  device = rtcNewDevice("threads=1");
  if (!device) throw std::runtime_error("Embree: cannot create a device");
  const auto n_obj = static_cast<std::uint32_t>(scene.objects.size());
  object_bounds.clear();
  bounds.setEmpty();
  for (const Object& o : scene.objects) {
    T_object_world.push_back(o.T_world_object.inverse());
    object_bounds.push_back(o.bounds());
    bounds.extend(object_bounds.back());
  }

  // Ray scene: every box and mesh as triangles in one geometry, cylinders as user prims.
  std::vector<float> verts;
  std::vector<unsigned> tris;
  auto add_vertex = [&](const Eigen::Vector3d& v) {
    verts.insert(verts.end(), {static_cast<float>(v.x()), static_cast<float>(v.y()),
                               static_cast<float>(v.z())});
    return static_cast<unsigned>(verts.size() / 3 - 1);
  };
  mesh_index.assign(n_obj, {});
  for (std::uint32_t i = 0; i < n_obj; ++i) {
    const Object& o = scene.objects[i];
    if (o.kind == ShapeKind::Box) {
      unsigned base = 0;
      for (int k = 0; k < 8; ++k) {
        const Eigen::Vector3d corner((k & 1) ? 1 : -1, (k & 2) ? 1 : -1, (k & 4) ? 1 : -1);
        const unsigned id = add_vertex(o.T_world_object * corner.cwiseProduct(o.half_extents));
        if (k == 0) base = id;
      }
      static constexpr int kFaces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6},
                                            {0, 1, 4}, {1, 5, 4}, {2, 6, 3}, {3, 6, 7},
                                            {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
      for (const auto& f : kFaces) {
        tris.insert(tris.end(), {base + f[0], base + f[1], base + f[2]});
        tri_object.push_back(i);
      }
    } else if (o.kind == ShapeKind::Mesh) {
      if (!o.mesh || o.mesh->triangles.empty())
        throw std::invalid_argument("SimWorld: mesh object " + std::to_string(i) + " is empty");
      const auto base = static_cast<unsigned>(verts.size() / 3);
      for (const auto& v : o.mesh->vertices) add_vertex(v.cast<double>());
      for (const auto& t : o.mesh->triangles) {
        tris.insert(tris.end(), {base + t[0], base + t[1], base + t[2]});
        tri_object.push_back(i);
      }
      mesh_index[i] = {mesh_scene(device, *o.mesh), o.mesh.get()};
    } else {
      cyl_object.push_back(i);
    }
  }
  ray_scene = rtcNewScene(device);
  rtcSetSceneBuildQuality(ray_scene, RTC_BUILD_QUALITY_HIGH);
  if (!tris.empty()) {
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), verts.size() / 3));
    std::copy(verts.begin(), verts.end(), v);
    auto* ix = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), tris.size() / 3));
    std::copy(tris.begin(), tris.end(), ix);
    rtcCommitGeometry(g);
    tri_geom = rtcAttachGeometry(ray_scene, g);
    rtcReleaseGeometry(g);
  }
  if (!cyl_object.empty()) {
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(g, static_cast<unsigned>(cyl_object.size()));
    rtcSetGeometryUserData(g, this);
    rtcSetGeometryBoundsFunction(g, cylinder_bounds_cb, this);
    rtcSetGeometryIntersectFunction(g, cylinder_intersect_cb);
    rtcSetGeometryOccludedFunction(g, cylinder_occluded_cb);
    rtcCommitGeometry(g);
    cyl_geom = rtcAttachGeometry(ray_scene, g);
    rtcReleaseGeometry(g);
  }
  rtcCommitScene(ray_scene);

  object_scene = rtcNewScene(device);
  if (n_obj > 0) {
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(g, n_obj);
    rtcSetGeometryUserData(g, this);
    rtcSetGeometryBoundsFunction(g, object_bounds_cb, this);
    rtcCommitGeometry(g);
    rtcAttachGeometry(object_scene, g);
    rtcReleaseGeometry(g);
  }
  rtcCommitScene(object_scene);
  check_device(device, "building the world's BVH");
}

bool SimWorld::Impl::inside_mesh(std::uint32_t obj, const Eigen::Vector3d& p) const {
  // Orientation of the first surface hit along three fixed directions, majority vote: a
  // back face seen first means p is enclosed by the (outward-oriented) surface.
  static const Eigen::Vector3d kDirs[3] = {Eigen::Vector3d(0.5773, 0.5774, 0.5773).normalized(),
                                           Eigen::Vector3d(-0.7071, 0.1, 0.7).normalized(),
                                           Eigen::Vector3d(0.2, -0.9, -0.38).normalized()};
  int votes = 0;
  for (const auto& d : kDirs) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRayHit rh{};
    rh.ray.org_x = static_cast<float>(p.x());
    rh.ray.org_y = static_cast<float>(p.y());
    rh.ray.org_z = static_cast<float>(p.z());
    rh.ray.dir_x = static_cast<float>(d.x());
    rh.ray.dir_y = static_cast<float>(d.y());
    rh.ray.dir_z = static_cast<float>(d.z());
    rh.ray.tnear = 0.f;
    rh.ray.tfar = kInfF;
    rh.ray.mask = 0xffffffffu;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(mesh_index[obj].scene, &ctx, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
    // Embree's Ng for a triangle (v0, v1, v2) is (v1 - v0) x (v2 - v0)... up to sign
    // convention; recompute it from the vertices to be sure.
    const Eigen::Vector3i& t = mesh_index[obj].mesh->triangles[rh.hit.primID];
    const auto& V = mesh_index[obj].mesh->vertices;
    const Eigen::Vector3d n = (V[t[1]] - V[t[0]]).cast<double>().cross((V[t[2]] - V[t[0]]).cast<double>());
    if (n.dot(d) > 0) ++votes;
  }
  return votes >= 2;
}

double SimWorld::Impl::mesh_signed_distance(std::uint32_t obj, const Eigen::Vector3d& p,
                                            double radius) const {
  const Object& o = scene.objects[obj];
  bool inside = false;
  if (o.solid && object_bounds[obj].contains(p)) inside = inside_mesh(obj, p);
  NearestTriangleQuery q{mesh_index[obj].mesh, p, kInf};
  RTCPointQuery pq;
  pq.x = static_cast<float>(p.x());
  pq.y = static_cast<float>(p.y());
  pq.z = static_cast<float>(p.z());
  pq.time = 0.f;
  // Inside, the surface may be farther than the current best (which is positive).
  pq.radius = inside ? kInfF : static_cast<float>(std::min(radius + o.shell_half_thickness, 1e30));
  RTCPointQueryContext ctx;
  rtcInitPointQueryContext(&ctx);
  rtcPointQuery(mesh_index[obj].scene, &pq, &ctx, nearest_triangle_cb, &q);
  if (o.solid) return inside ? -q.best : q.best;
  return q.best - o.shell_half_thickness;
}

double SimWorld::Impl::query(const Eigen::Vector3d& p, double radius) const {
  std::vector<std::uint32_t> meshes;
  ObjectQuery q{this, p, radius, &meshes};
  RTCPointQuery pq;
  pq.x = static_cast<float>(p.x());
  pq.y = static_cast<float>(p.y());
  pq.z = static_cast<float>(p.z());
  pq.time = 0.f;
  pq.radius = std::isinf(radius) ? kInfF : static_cast<float>(radius);
  RTCPointQueryContext ctx;
  rtcInitPointQueryContext(&ctx);
  rtcPointQuery(object_scene, &pq, &ctx, object_query_cb, &q);
  std::sort(meshes.begin(), meshes.end());
  for (std::uint32_t m : meshes)
    q.best = std::min(q.best, mesh_signed_distance(m, p, std::max(q.best, 0.0)));
  return q.best;
}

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

void SimWorld::intersect(const BatchRay* rays, BatchHit* hits, int n, bool coherent) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  ctx.flags = coherent ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
  constexpr int P = 8;
  for (int start = 0; start < n; start += P) {
    const int m = std::min(P, n - start);
    alignas(32) int valid[P];
    alignas(32) RTCRayHit8 rh;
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
    rtcIntersect8(valid, impl_->ray_scene, &ctx, &rh);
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
      h.object = g == impl_->tri_geom ? impl_->tri_object[rh.hit.primID[i]]
                                      : impl_->cyl_object[rh.hit.primID[i]];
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
