// The MapQuery conformance suite: every map backend integrates the same analytic scene (the box
// room rendered by ray casting) and must give the answers the contract promises — state, distance,
// gradient direction, ray queries, the planning spheres, snapshot immutability, thread safety —
// within a voxel of the exact geometry. A new backend joins by adding one Backend below.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "augplan/maps/tsdf_esdf_mapper.hpp"
#include "augplan/maps_octomap/octomap_mapper.hpp"
#include "box_room.hpp"

using namespace augplan;

namespace {

constexpr int kFrames = 16;
constexpr double kRes = 0.10;
constexpr double kRange = 5.0;

const box_room::World& world() { return box_room::world(); }

/// Depth frames of the test path (rendered once per process).
const std::vector<Image<float>>& frames() { return box_room::path_frames(kFrames); }

/// What a backend must offer the suite: integrate a frame, apply the planning spheres around the
/// robot (the backend's own mechanism), and hand out an immutable snapshot.
struct Backend {
  std::string name;
  std::function<void(int frame)> integrate;
  std::function<void(const Eigen::Vector3d& robot)> spheres;
  std::function<std::shared_ptr<const MapQuery>()> snapshot;
};

struct SphereRadii {
  double clear = 0.0, occupied = 0.0;  // m; unknown within: free / an obstacle (both backends)
};

Backend make_tsdf(SphereRadii r) {
  maps::MapperConfig c;
  c.voxel_size = kRes;
  c.truncation = 3 * kRes;
  c.max_ray_length = kRange;
  c.occupied_sphere_radius = r.occupied;
  c.clear_sphere_radius = r.clear;
  auto m = std::make_shared<maps::TsdfEsdfMapper>(c);
  auto pending = std::make_shared<bool>(false);
  Backend b;
  b.name = "tsdf";
  b.integrate = [m, pending](int k) {
    const CameraInfo info = box_room::camera_info();
    maps::DepthFrame f;
    f.depth = frames()[k].data();
    f.width = info.width;
    f.height = info.height;
    f.fx = info.fx, f.fy = info.fy, f.cx = info.cx, f.cy = info.cy;
    f.T_world_camera = box_room::camera_pose(k, kFrames);
    m->integrate_depth(f);
    *pending = true;
  };
  b.spheres = [m](const Eigen::Vector3d& robot) { m->update_esdf(robot); };
  b.snapshot = [m, pending]() -> std::shared_ptr<const MapQuery> {
    if (*pending) m->update_esdf(std::nullopt);
    *pending = false;
    return m->snapshot();
  };
  return b;
}

Backend make_octomap(SphereRadii r) {
  maps_octomap::OctomapParams p;
  p.resolution = kRes;
  p.max_range = kRange;
  p.unknown_is_occupied = false;
  p.occupied_sphere_radius = r.occupied;
  p.clear_sphere_radius = r.clear;
  auto m = std::make_shared<maps_octomap::OctomapMapper>(p);
  Backend b;
  b.name = "octomap";
  b.integrate = [m](int k) {
    m->integrate_depth(frames()[k], box_room::camera_info(), box_room::camera_pose(k, kFrames));
  };
  b.spheres = [m](const Eigen::Vector3d& robot) {
    m->apply_clear_sphere(robot);
    m->apply_occupied_sphere(robot);
  };
  b.snapshot = [m]() -> std::shared_ptr<const MapQuery> { return m->snapshot(); };
  return b;
}

std::vector<std::function<Backend(SphereRadii)>> all_backends() { return {make_tsdf, make_octomap}; }

/// Voxel centres (of a kRes grid aligned at 0) in the free interior of the room.
template <typename F>
void for_each_voxel_centre(F&& f) {
  for (double z = kRes / 2; z < 3.0; z += kRes)
    for (double y = -3.0 + kRes / 2; y < 3.0; y += kRes)
      for (double x = -4.0 + kRes / 2; x < 4.0; x += kRes) f(Eigen::Vector3d(x, y, z));
}

Eigen::Vector3d exact_gradient(const Eigen::Vector3d& p) {
  const double h = 1e-3;
  Eigen::Vector3d g;
  for (int a = 0; a < 3; ++a) {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    d[a] = h;
    g[a] = (world().signed_distance(p + d) - world().signed_distance(p - d)) / (2 * h);
  }
  return g;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5))];
}

std::shared_ptr<const MapQuery> integrated(Backend& b, int from = 0, int to = kFrames) {
  for (int k = from; k < to; ++k) b.integrate(k);
  return b.snapshot();
}

}  // namespace

TEST_CASE("conformance: resolution, backend name and bounds", "[maps][maps_octomap][conformance]") {
  for (const auto& make : all_backends()) {
    Backend b = make({});
    const auto s = integrated(b);
    INFO(b.name);
    CHECK(s->backend() == b.name);
    CHECK(s->resolution() == Approx(kRes));
    // Bounds cover the observed room (the camera sees every wall of it) within a voxel block.
    const Eigen::AlignedBox3d bb = s->bounds();
    CHECK(bb.min().x() <= -3.9);
    CHECK(bb.max().x() >= 3.9);
    CHECK(bb.min().y() <= -2.9);
    CHECK(bb.max().y() >= 2.9);
    CHECK(bb.contains(box_room::camera_pose(3, kFrames).translation()));
  }
}

TEST_CASE("conformance: voxel state matches the geometry", "[maps][maps_octomap][conformance]") {
  for (const auto& make : all_backends()) {
    Backend b = make({});
    const auto s = integrated(b);
    INFO(b.name);
    long clear_free = 0, clear_free_ok = 0, clear_free_known = 0, deep_solid_known = 0, deep_solid_ok = 0;
    long mismatch = 0, wrong_free = 0;
    for_each_voxel_centre([&](const Eigen::Vector3d& p) {
      const double sdf = world().signed_distance(p);
      const VoxelState st = s->state(p);
      // Contract: state() and observed_state() agree when no sphere was applied.
      if (st != s->observed_state(p)) ++mismatch;
      if (sdf > 1.5 * kRes) {
        ++clear_free;
        if (st != VoxelState::Unknown) {
          ++clear_free_known;
          clear_free_ok += st == VoxelState::Free;
        }
      } else if (sdf < -1.5 * kRes && st != VoxelState::Unknown) {
        ++deep_solid_known;  // behind a box's surface: unknown or occupied, never free
        deep_solid_ok += st == VoxelState::Occupied;
      }
      if (sdf < -0.9 * kRes && st == VoxelState::Free) ++wrong_free;
    });
    // Every measured surface point has an occupied voxel within one voxel of it (the 27 voxels
    // around the one containing it): obstacles are where the sensor saw them, to a voxel.
    long surface = 0, surface_located = 0;
    const CameraInfo info = box_room::camera_info();
    for (int k = 0; k < kFrames; ++k) {
      const Eigen::Isometry3d T = box_room::camera_pose(k, kFrames);
      for (int v = 5; v < info.height; v += 10)
        for (int u = 5; u < info.width; u += 10) {
          const float z = frames()[k].at(u, v);
          if (!(z > 0) || z > kRange - 0.2) continue;
          const Eigen::Vector3d q = T * Eigen::Vector3d((u - info.cx) / info.fx * z, (v - info.cy) / info.fy * z, z);
          ++surface;
          bool found = false;
          for (int dz = -1; dz <= 1 && !found; ++dz)
            for (int dy = -1; dy <= 1 && !found; ++dy)
              for (int dx = -1; dx <= 1 && !found; ++dx)
                found = s->state(q + kRes * Eigen::Vector3d(dx, dy, dz)) == VoxelState::Occupied;
          surface_located += found;
        }
    }
    std::printf("conformance %s: free %ld (known %ld, free %ld), inside boxes known %ld (occupied %ld), "
                "surface points %ld (occupied voxel within one voxel %ld), free inside a solid %ld\n",
                b.name.c_str(), clear_free, clear_free_known, clear_free_ok, deep_solid_known, deep_solid_ok, surface,
                surface_located, wrong_free);
    CHECK(mismatch == 0);
    CHECK(clear_free_known > clear_free / 3);                   // the path sees much of the room
    CHECK(double(clear_free_ok) / clear_free_known > 0.995);    // what is known away from surfaces is free
    REQUIRE(surface > 5000);
    CHECK(double(surface_located) / surface > 0.995);
    CHECK(wrong_free < 20);
    CHECK(deep_solid_ok == deep_solid_known);
  }
}

TEST_CASE("conformance: distance and gradient within a voxel of the exact field", "[maps][maps_octomap][conformance]") {
  for (const auto& make : all_backends()) {
    // Distance to measured obstacles only (the ESDF's meaning without the occupied sphere).
    Backend b = make({});
    const auto s = integrated(b);
    INFO(b.name);
    std::vector<double> err;
    long grad_n = 0, grad_ok = 0, unknown_nearby = 0;
    for_each_voxel_centre([&](const Eigen::Vector3d& p) {
      const double sdf = world().signed_distance(p);
      if (sdf < 2 * kRes || sdf > 1.2) return;
      if (s->observed_state(p) != VoxelState::Free) return;
      // Only where everything within the exact distance was observed: the true nearest surface
      // is then in the map (elsewhere a backend may legitimately report more clearance).
      bool seen = true;
      for (int a = 0; a < 3 && seen; ++a)
        for (double sign : {-1.0, 1.0}) {
          Eigen::Vector3d q = p;
          q[a] += sign * std::max(0.0, sdf - kRes);
          if (s->observed_state(q) == VoxelState::Unknown) seen = false;
        }
      if (!seen) {
        ++unknown_nearby;
        return;
      }
      const auto d = s->distance(p);
      REQUIRE(d);
      err.push_back(std::abs(d->distance - sdf));
      if (d->gradient.norm() > 0.5) {
        const Eigen::Vector3d g = exact_gradient(p);
        // Sign of the gradient: away from the obstacle (skip ridges where the exact one flips).
        if (g.norm() > 0.9) {
          ++grad_n;
          grad_ok += d->gradient.dot(g) > 0;
        }
      }
    });
    const double p50 = percentile(err, 0.5), p95 = percentile(err, 0.95);
    std::printf("conformance %s: distance |error| median %.3f m, p95 %.3f m over %zu voxels; gradient sign %ld/%ld\n",
                b.name.c_str(), p50, p95, err.size(), grad_ok, grad_n);
    REQUIRE(err.size() > 10000);
    CHECK(p50 < 0.5 * kRes);
    CHECK(p95 < 1.5 * kRes);
    REQUIRE(grad_n > 10000);
    CHECK(double(grad_ok) / grad_n > 0.97);
    // Inside a solid the distance is never positive beyond a voxel; unobserved space has none.
    const Eigen::Vector3d in_box = box_room::world().boxes()[0].box.center();
    if (const auto d = s->distance(in_box)) CHECK(d->distance < kRes);
    CHECK_FALSE(s->distance(Eigen::Vector3d(20, 20, 20)));
    CHECK(s->state(Eigen::Vector3d(20, 20, 20)) == VoxelState::Unknown);
  }
}

TEST_CASE("conformance: ray queries hit the first surface within a voxel", "[maps][maps_octomap][conformance]") {
  for (const auto& make : all_backends()) {
    Backend b = make({});
    const auto s = integrated(b);
    INFO(b.name);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<double> err, surface_err;  // along the ray; the hit point's distance to the surface
    long rays = 0, missed = 0;
    for (int k = 0; k < kFrames; ++k) {
      const Eigen::Isometry3d T = box_room::camera_pose(k, kFrames);
      for (int i = 0; i < 40; ++i) {
        // Directions inside the camera's field of view, where the map observed the space.
        const Eigen::Vector3d d_c(0.55 * u(rng), 0.42 * u(rng), 1.0);  // the 320 x 240 frustum, 0.61 x 0.46
        const Eigen::Vector3d dir = (T.linear() * d_c).normalized();
        const auto truth = world().raycast(T.translation(), dir, kRange - 0.3);
        if (!truth) continue;
        ++rays;
        const auto hit = s->raycast(T.translation(), dir, kRange, false);
        if (!hit) {
          ++missed;
          continue;
        }
        err.push_back((*hit - T.translation()).norm() - truth->distance);
        surface_err.push_back(std::abs(world().signed_distance(*hit)));
        // With unknown blocking, the ray can only stop earlier or at the same surface.
        const auto hit_u = s->raycast(T.translation(), dir, kRange, true);
        REQUIRE(hit_u);
        CHECK((*hit_u - T.translation()).norm() <= (*hit - T.translation()).norm() + 1e-9);
      }
    }
    std::vector<double> abs_err;
    for (double e : err) abs_err.push_back(std::abs(e));
    std::printf("conformance %s: %ld rays, %ld missed, along the ray: error median %+.3f m, |error| p95 %.3f m; hit "
                "point to the surface: median %.3f m, p95 %.3f m\n",
                b.name.c_str(), rays, missed, percentile(err, 0.5), percentile(abs_err, 0.95),
                percentile(surface_err, 0.5), percentile(surface_err, 0.95));
    REQUIRE(rays > 500);
    CHECK(missed <= rays / 100);
    // The hit lies on the surface to a voxel and never more than a voxel beyond it. (TSDF
    // interpolates the zero crossing; OctoMap answers with the ray's entry into the first
    // occupied voxel, and this room's walls lie on voxel faces, so the voxel in front of each
    // wall holds its surface: the entry is one voxel before it, further along grazing rays.)
    CHECK(percentile(surface_err, 0.5) <= kRes + 1e-3);
    CHECK(percentile(surface_err, 0.95) <= kRes + 1e-3);
    CHECK(percentile(err, 0.99) < 1.0 * kRes);
    // A ray that stays in free space returns nothing when unknown does not block.
    const Eigen::Isometry3d T = box_room::camera_pose(0, kFrames);
    CHECK_FALSE(s->raycast(T.translation(), T.linear().col(2), 0.3, false));
  }
}

TEST_CASE("conformance: the planning spheres are assumptions, not observations", "[maps][maps_octomap][conformance]") {
  const Eigen::Isometry3d T0 = box_room::camera_pose(0, kFrames);
  const Eigen::Vector3d c = T0.translation();
  const Eigen::Vector3d behind_near = c - 0.6 * T0.linear().col(2);  // unseen by frame 0
  const Eigen::Vector3d behind_far = c - 1.4 * T0.linear().col(2);
  for (const auto& make : all_backends()) {
    // Clear sphere of 1 m (voxblox's meaning): unknown space near the robot is free to plan in.
    Backend b = make({.clear = 1.0, .occupied = 0.0});
    b.integrate(0);
    b.spheres(c);
    const auto s = b.snapshot();
    INFO(b.name);
    CHECK(s->state(behind_near) == VoxelState::Free);
    CHECK(s->observed_state(behind_near) == VoxelState::Unknown);
    const auto d = s->distance(behind_near);
    REQUIRE(d);
    CHECK(d->distance > 0.3);
    CHECK(s->state(behind_far) == VoxelState::Unknown);
    CHECK(s->observed_state(c + 0.5 * T0.linear().col(2)) == VoxelState::Free);  // seen stays seen

    // Unknown treated as occupied: in open space just in front of a camera, the distance
    // shrinks to the unknown space beside the narrow frustum (half-width 0.24 m at 0.4 m).
    int k = 0;
    Eigen::Vector3d ahead;
    for (; k < kFrames; ++k) {
      const Eigen::Isometry3d T = box_room::camera_pose(k, kFrames);
      ahead = T.translation() + 0.4 * T.linear().col(2);
      if (world().signed_distance(ahead) > 0.8) break;
    }
    REQUIRE(k < kFrames);
    Backend o = make({.clear = 0.0, .occupied = 3.0});
    o.integrate(k);
    o.spheres(box_room::camera_pose(k, kFrames).translation());
    const auto so = o.snapshot();
    Backend plain = make({});
    plain.integrate(k);
    const auto sp = plain.snapshot();
    const auto d_occ = so->distance(ahead), d_plain = sp->distance(ahead);
    REQUIRE(d_occ);
    REQUIRE(d_plain);
    std::printf("conformance %s: 0.4 m ahead of camera %d: distance %.3f m with unknown as occupied, %.3f m "
                "without (exact %.3f m)\n",
                b.name.c_str(), k, d_occ->distance, d_plain->distance, world().signed_distance(ahead));
    CHECK(d_occ->distance < 0.3);
    CHECK(d_plain->distance > 0.6);
    CHECK(so->observed_state(behind_near) == VoxelState::Unknown);
    // The occupied sphere: unseen space within 3 m is an obstacle to plan around, not an
    // observation; beyond it, unknown.
    const Eigen::Isometry3d Tk = box_room::camera_pose(k, kFrames);
    const Eigen::Vector3d unseen_near = Tk.translation() - 1.4 * Tk.linear().col(2);
    const Eigen::Vector3d unseen_far = Tk.translation() - 3.6 * Tk.linear().col(2);
    REQUIRE(sp->state(unseen_near) == VoxelState::Unknown);
    CHECK(so->state(unseen_near) == VoxelState::Occupied);
    CHECK(so->observed_state(unseen_near) == VoxelState::Unknown);
    CHECK(so->state(unseen_far) == VoxelState::Unknown);
    // Rays stop there too, even when unknown space does not block them.
    const Eigen::Vector3d back = -Tk.linear().col(2);
    const auto hit = so->raycast(Tk.translation() + 0.2 * back, back, 2.0, false);
    INFO("ray into the occupied sphere");
    REQUIRE(hit);
    CHECK((*hit - Tk.translation()).norm() < 1.5);
    // Sticky until observed: the clear sphere arriving later does not free it.
    o.spheres(unseen_near + Eigen::Vector3d(0.3, 0.0, 0.0));
    CHECK(o.snapshot()->state(unseen_near) == VoxelState::Occupied);
  }
}

TEST_CASE("conformance: snapshots are immutable and safe to read from several threads", "[maps][maps_octomap][conformance]") {
  for (const auto& make : all_backends()) {
    Backend b = make({});
    const auto first = integrated(b, 0, 4);
    INFO(b.name);
    std::vector<Eigen::Vector3d> probes;
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> ux(-3.9, 3.9), uy(-2.9, 2.9), uz(0.1, 2.9);
    for (int i = 0; i < 4000; ++i) probes.emplace_back(ux(rng), uy(rng), uz(rng));
    auto answers = [&](const MapQuery& m, std::size_t from, std::size_t step) {
      std::vector<double> out;
      for (std::size_t i = from; i < probes.size(); i += step) {
        out.push_back(static_cast<double>(m.state(probes[i])));
        const auto d = m.distance(probes[i]);
        out.push_back(d ? d->distance : -99.0);
      }
      return out;
    };
    const std::vector<double> before = answers(*first, 0, 1);
    // Four readers of the old snapshot while the mapper keeps integrating.
    std::vector<std::vector<double>> seen(4);
    std::vector<std::thread> readers;
    for (int t = 0; t < 4; ++t)
      readers.emplace_back([&, t] {
        for (int rep = 0; rep < 3; ++rep) seen[t] = answers(*first, 0, 1);
      });
    for (int k = 4; k < kFrames; ++k) b.integrate(k);
    const auto later = b.snapshot();
    for (auto& r : readers) r.join();
    for (int t = 0; t < 4; ++t) CHECK(seen[t] == before);
    CHECK(answers(*first, 0, 1) == before);
    CHECK(answers(*later, 0, 1) != before);  // the new snapshot does see the new frames
  }
}
