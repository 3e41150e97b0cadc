// map.octomap backend on the analytic box room: occupancy vs geometry, EDT distances, raycasts,
// snapshot immutability.
#include <octomap/OcTree.h>

#include <atomic>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <thread>

#include "augplan/maps_octomap/depth_cloud.hpp"
#include "augplan/maps_octomap/octomap_mapper.hpp"
#include "box_room.hpp"

using namespace augplan;
using namespace augplan::maps_octomap;

namespace {

constexpr int kFrames = 12;

const box_room::World& world() { return box_room::world(); }

/// Depth frames of the test path (rendered once per process).
const std::vector<Image<float>>& frames() { return box_room::path_frames(kFrames); }

void integrate(OctomapMapper& m, int from, int to) {
  const CameraInfo c = box_room::camera_info();
  for (int k = from; k < to; ++k) m.integrate_depth(frames()[k], c, box_room::camera_pose(k, kFrames));
}

/// Voxel centres of a grid over the room and its walls at `res`.
template <typename F>
void for_each_voxel(double res, F&& f) {
  const Eigen::Vector3d lo(-4.3, -3.3, -0.3), hi(4.3, 3.3, 3.3);
  for (double z = std::floor(lo.z() / res) * res + res / 2; z < hi.z(); z += res)
    for (double y = std::floor(lo.y() / res) * res + res / 2; y < hi.y(); y += res)
      for (double x = std::floor(lo.x() / res) * res + res / 2; x < hi.x(); x += res) f(Eigen::Vector3d(x, y, z));
}

struct Census {
  long occupied = 0, occupied_near_surface = 0;
  long free = 0, free_in_free_space = 0, free_deep_in_solid = 0;
  long deep_solid = 0, deep_solid_unknown = 0;
  long open_space = 0, open_space_free = 0;  // sdf > 1 voxel
};

Census census(const MapQuery& m, double res) {
  Census c;
  const double half_diag = 0.5 * std::sqrt(3.0) * res + 1e-6;
  for_each_voxel(res, [&](const Eigen::Vector3d& p) {
    const double s = world().signed_distance(p);
    const VoxelState st = m.state(p);
    if (st == VoxelState::Occupied) {
      ++c.occupied;
      if (std::abs(s) <= half_diag) ++c.occupied_near_surface;
    } else if (st == VoxelState::Free) {
      ++c.free;
      if (s > 0) ++c.free_in_free_space;
      if (s < -res) ++c.free_deep_in_solid;
    }
    if (s < -res) {
      ++c.deep_solid;
      if (st == VoxelState::Unknown) ++c.deep_solid_unknown;
    }
    if (s > res) {
      ++c.open_space;
      if (st == VoxelState::Free) ++c.open_space_free;
    }
  });
  return c;
}

}  // namespace

TEST_CASE("the analytic renderer reproduces the box_room data set", "[maps_octomap]") {
  const auto poses = box_room::dataset_poses();
  const auto real = box_room::dataset_depth(0);
  if (poses.empty() || real.empty()) {
    WARN("box_room_320x240 not found under " << box_room::dataset_dir() << "; skipped");
    return;
  }
  const auto mine = box_room::render_depth(world(), box_room::camera_info(), poses[0], 1000.0);
  long n = 0, close = 0;
  for (std::size_t i = 0; i < real.size(); ++i) {
    if (real.data()[i] <= 0) continue;
    ++n;
    if (std::abs(real.data()[i] - mine.data()[i]) < 1e-3) ++close;
  }
  INFO(close << " of " << n << " pixels within 1 mm");
  REQUIRE(n > 70000);
  CHECK(close >= 0.99 * n);
}

TEST_CASE("free / occupied / unknown agree with the room geometry", "[maps_octomap]") {
  OctomapParams p;  // 10 cm, 5 m, discretize, OctoMap probabilities
  OctomapMapper mapper(p);
  integrate(mapper, 0, kFrames);
  const auto snap = mapper.snapshot();
  REQUIRE(snap->backend() == "octomap");
  REQUIRE(snap->resolution() == Approx(0.1));
  const Census c = census(*snap, 0.1);
  const double occ_ok = double(c.occupied_near_surface) / c.occupied;
  const double free_ok = double(c.free_in_free_space) / c.free;
  const double unknown_ok = double(c.deep_solid_unknown) / c.deep_solid;
  const double coverage = double(c.open_space_free) / c.open_space;
  std::printf("[octomap 10 cm, %d frames] occupied %ld (%.4f near surface), free %ld (%.4f in free space, %ld deep "
              "in solid), solid interior unknown %.4f, open space observed free %.4f, nodes %zu\n",
              kFrames, c.occupied, occ_ok, c.free, free_ok, c.free_deep_in_solid, unknown_ok, coverage,
              mapper.num_nodes());
  CHECK(c.occupied > 5000);
  CHECK(occ_ok > 0.99);
  CHECK(free_ok > 0.995);
  CHECK(c.free_deep_in_solid == 0);
  CHECK(unknown_ok > 0.999);
  CHECK(coverage > 0.35);  // 12 frames of one circle: much of the room is never seen
  // Bounds: everything observed lies in the room plus one voxel.
  const auto b = snap->bounds();
  CHECK((b.min().array() >= Eigen::Array3d(-4.2, -3.2, -0.2)).all());
  CHECK((b.max().array() <= Eigen::Array3d(4.2, 3.2, 3.2)).all());
}

TEST_CASE("EDT distances match the exact distance in observed space", "[maps_octomap]") {
  for (const bool unknown_occ : {false, true}) {
    OctomapParams p;
    p.unknown_is_occupied = unknown_occ;
    OctomapMapper mapper(p);
    integrate(mapper, 0, kFrames);
    const auto snap = mapper.snapshot();
    double se = 0, se_band = 0;
    long n = 0, n_band = 0, optimistic = 0, very_optimistic = 0;
    for_each_voxel(0.1, [&](const Eigen::Vector3d& q) {
      if (snap->state(q) != VoxelState::Free) return;
      const auto d = snap->distance(q);
      REQUIRE(d);
      const double s = std::min(world().signed_distance(q), p.max_distance);
      const double e = d->distance - s;
      se += e * e;
      ++n;
      if (s < 0.5) se_band += e * e, ++n_band;
      if (e > 0.5 * std::sqrt(3.0) * p.resolution + 1e-6) ++optimistic;
      if (e > 2 * p.resolution) ++very_optimistic;
    });
    const double rmse = std::sqrt(se / n), rmse_band = std::sqrt(se_band / n_band);
    std::printf("[EDT unknown_is_occupied=%d] RMSE %.4f m over %ld free voxels, %.4f m within 0.5 m of surfaces "
                "(%ld), %ld voxels over-estimated by > half a diagonal\n",
                unknown_occ, rmse, n, rmse_band, n_band, optimistic);
    if (!unknown_occ) {
      CHECK(rmse < 2 * p.resolution);
      CHECK(rmse_band < 1 * p.resolution);
    } else {
      // Unknown counts as an obstacle: (almost) never farther than the true obstacle. Voxel
      // centres are up to half a diagonal from the surface they hold; a surface lying on a voxel
      // face may leave the voxel in front free, one more voxel.
      CHECK(optimistic < 0.005 * n);
      CHECK(very_optimistic == 0);
      CHECK(rmse_band < 2 * p.resolution);
    }
    // Unknown space has no distance; occupied voxels are at 0.
    CHECK_FALSE(snap->distance(Eigen::Vector3d(2.0, 0.0, 0.6)));  // inside box 1
    CHECK_FALSE(snap->distance(Eigen::Vector3d(0.0, 0.0, 1.4)));  // behind every camera
  }
}

TEST_CASE("gradients point away from the nearest obstacle", "[maps_octomap]") {
  OctomapParams p;
  p.unknown_is_occupied = false;
  OctomapMapper mapper(p);
  integrate(mapper, 0, kFrames);
  const auto snap = mapper.snapshot();
  struct Probe {
    Eigen::Vector3d p, away;
  };
  // Points 0.4-0.6 m from one surface and well away from every other one.
  const std::vector<Probe> probes{{{3.45, 0.05, 1.55}, {-1, 0, 0}},   // +x wall
                                  {{-3.45, -1.05, 1.55}, {1, 0, 0}},  // -x wall
                                  {{0.05, 2.45, 1.55}, {0, -1, 0}},   // +y wall
                                  {{2.05, 0.05, 1.75}, {0, 0, 1}},    // top of box 1
                                  {{1.45, -1.35, 0.45}, {0, 0, 1}}};  // floor (not observed)
  int checked = 0;
  for (const auto& pr : probes) {
    if (snap->state(pr.p) != VoxelState::Free) continue;
    // Only where the surface itself was observed (else the distance is to something else).
    const double s = world().signed_distance(pr.p);
    if (snap->state(pr.p - pr.away * (s - 0.02)) != VoxelState::Occupied &&
        snap->state(pr.p - pr.away * (s + 0.02)) != VoxelState::Occupied)
      continue;
    const auto d = snap->distance(pr.p);
    REQUIRE(d);
    INFO("probe " << pr.p.transpose() << " distance " << d->distance << " gradient " << d->gradient.transpose());
    CHECK(d->gradient.norm() == Approx(1.0));
    CHECK(d->gradient.dot(pr.away) > 0.9);
    CHECK(d->distance == Approx(world().signed_distance(pr.p)).margin(0.1));
    ++checked;
  }
  CHECK(checked >= 3);
}

TEST_CASE("raycasts stop at occupied and, when asked, unknown voxels", "[maps_octomap]") {
  OctomapMapper mapper(OctomapParams{});
  integrate(mapper, 0, kFrames);
  const auto snap = mapper.snapshot();
  int hits = 0;
  for (int k = 0; k < kFrames; k += 3) {
    const Eigen::Isometry3d T = box_room::camera_pose(k, kFrames);
    const Eigen::Vector3d o = T.translation() + 0.3 * T.linear().col(2);
    for (const Eigen::Vector3d& d_c : {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0.3, -0.2, 1)}) {
      const Eigen::Vector3d d = (T.linear() * d_c).normalized();
      const auto truth = world().raycast(o, d, 10.0);
      REQUIRE(truth);
      const auto hit = snap->raycast(o, d, 10.0, true);
      REQUIRE(hit);
      INFO("frame " << k << " truth " << truth->distance << " map " << (*hit - o).norm());
      // The entry point into the first occupied voxel, which holds the surface: within a voxel
      // diagonal of the surface (along a grazing ray that can be far before the true hit).
      CHECK(std::abs(world().signed_distance(*hit)) <= std::sqrt(3.0) * 0.1 + 1e-6);
      CHECK((*hit - o).norm() <= truth->distance + 1e-6);
      ++hits;
      // A max range short of that voxel gives no hit.
      CHECK_FALSE(snap->raycast(o, d, (*hit - o).norm() - 0.05, false));
    }
  }
  CHECK(hits == 8);
  // From the unobserved centre of the room: blocked at once when unknown blocks.
  const Eigen::Vector3d c(0, 0, 1.4);
  REQUIRE(snap->state(c) == VoxelState::Unknown);
  const auto blocked = snap->raycast(c, Eigen::Vector3d(1, 0, 0), 5.0, true);
  REQUIRE(blocked);
  CHECK((*blocked - c).norm() < 1e-9);
  // Ignoring unknown space, the ray passes over box 1 and reaches the wall at x = 4 (the
  // occupied voxel holding it is [3.9, 4.0] or [4.0, 4.1]).
  const auto through = snap->raycast(c, Eigen::Vector3d(1, 0, 0), 5.0, false);
  REQUIRE(through);
  CHECK(through->x() == Approx(3.95).margin(0.051));
  CHECK(through->y() == Approx(0.0).margin(1e-6));
  // Zero direction and non-positive range: no hit, no crash.
  CHECK_FALSE(snap->raycast(c, Eigen::Vector3d::Zero(), 5.0, false));
  CHECK_FALSE(snap->raycast(c, Eigen::Vector3d::UnitX(), 0.0, false));
}

TEST_CASE("snapshots are immutable while the mapper goes on", "[maps_octomap]") {
  OctomapMapper mapper(OctomapParams{});
  integrate(mapper, 0, kFrames / 2);
  const auto first = mapper.snapshot();
  std::vector<Eigen::Vector3d> probes;
  for_each_voxel(0.2, [&](const Eigen::Vector3d& p) { probes.push_back(p); });
  auto record = [&](const MapQuery& m) {
    std::vector<std::pair<int, double>> r;
    for (const auto& p : probes) {
      const auto d = m.distance(p);
      r.emplace_back(static_cast<int>(m.state(p)), d ? d->distance : -1.0);
    }
    return r;
  };
  const auto before = record(*first);
  // Read the first snapshot from another thread while the mapper integrates.
  std::atomic<bool> done{false};
  std::atomic<long> mismatches{0}, reads{0};
  std::thread reader([&] {
    while (!done) {
      if (record(*first) != before) ++mismatches;
      ++reads;
    }
  });
  integrate(mapper, kFrames / 2, kFrames);
  const auto second = mapper.snapshot();
  done = true;
  reader.join();
  CHECK(reads > 0);
  CHECK(mismatches == 0);
  CHECK(record(*first) == before);
  const auto after = record(*second);
  long changed = 0;
  for (std::size_t i = 0; i < probes.size(); ++i) changed += after[i] != before[i];
  CHECK(changed > 1000);  // the second half of the path saw much more
  CHECK(first->tree() != &mapper.tree());  // shares nothing mutable (null: the field mirrors the states)
}

TEST_CASE("mapper options: cloud input, lazy evaluation, EDT bounds, no EDT", "[maps_octomap]") {
  const CameraInfo c = box_room::camera_info();
  OctomapParams p;
  p.lazy_eval = true;
  p.edt_box = Eigen::AlignedBox3d(Eigen::Vector3d(-4.5, -3.5, -0.5), Eigen::Vector3d(4.5, 3.5, 3.5));
  OctomapMapper a(p);
  OctomapMapper b(OctomapParams{});
  for (int k = 0; k < 3; ++k) {
    const Eigen::Isometry3d T = box_room::camera_pose(k, kFrames);
    // The same frame as a point cloud in the camera frame.
    PointCloud cloud;
    cloud.T_world_sensor = T;
    for (int v = 0; v < c.height; ++v)
      for (int u = 0; u < c.width; ++u)
        if (const float z = frames()[k].at(u, v); z > 0) cloud.points.push_back(c.back_project(u, v, z).cast<float>());
    a.integrate_cloud(cloud);
    b.integrate_depth(frames()[k], c, T);
  }
  const auto sa = a.snapshot(), sb = b.snapshot();
  long same = 0, n = 0;
  for_each_voxel(0.1, [&](const Eigen::Vector3d& q) {
    ++n;
    same += sa->state(q) == sb->state(q);
  });
  CHECK(same >= 0.99 * n);  // float rounding moves endpoints that lie on voxel faces
  REQUIRE(sa->distance_field());
  REQUIRE(sa->distance_field()->box);
  CHECK(sa->distance_field()->box->min().x() == -4.5);
  // Inside the box a distance, outside none (the box of edt_bounds restricts the answers).
  const Eigen::Vector3d inside = box_room::camera_pose(0, kFrames).translation();
  CHECK(sa->distance(inside));
  CHECK(sb->distance(inside));

  OctomapParams none;
  none.edt = false;
  OctomapMapper m(none);
  integrate(m, 0, 2);
  const auto s = m.snapshot();
  CHECK_FALSE(s->distance_field());
  CHECK_FALSE(s->distance(box_room::camera_pose(0, kFrames).translation()));

  OctomapParams bad;
  bad.prob_hit = 0.4;
  CHECK_THROWS_WITH(OctomapMapper(bad), Catch::Contains("prob_hit"));
  Image<float> wrong(10, 10, 1, 1.0f);
  CHECK_THROWS_WITH(m.integrate_depth(wrong, c, Eigen::Isometry3d::Identity()), Catch::Contains("10x10"));
}

TEST_CASE("clear sphere: unknown space near the sensor is assumed free, not observed, not saved", "[maps_octomap]") {
  OctomapParams p;
  p.clear_sphere_radius = 1.0;
  OctomapMapper m(p);
  const Eigen::Isometry3d T0 = box_room::camera_pose(0, kFrames);
  const Eigen::Vector3d c = T0.translation();
  // Behind the camera, 0.6 m away: the frame does not see it.
  const Eigen::Vector3d behind = c - 0.6 * T0.rotation().col(2);
  integrate(m, 0, 1);
  {
    const auto s = m.snapshot();
    CHECK(s->state(behind) == VoxelState::Unknown);
    CHECK_FALSE(s->distance(behind));
  }
  const std::size_t marked = m.apply_clear_sphere(c);
  // A 1 m ball holds about 4.19 / 0.001 voxels; the frame observed part of it.
  CHECK(marked > 1000);
  CHECK(marked < 4300);
  CHECK(m.apply_clear_sphere(c + Eigen::Vector3d(0.02, 0, 0)) == 0);  // moved less than half a voxel
  const auto s = m.snapshot();
  CHECK(s->state(behind) == VoxelState::Free);
  CHECK(s->observed_state(behind) == VoxelState::Unknown);
  const auto d = s->distance(behind);
  REQUIRE(d);
  CHECK(d->distance > 0.3);  // the camera sits 1 m or more from every wall of the test path
  CHECK(s->state(c - 1.3 * T0.rotation().col(2)) == VoxelState::Unknown);  // behind, outside the sphere
  // Observed free space stays observed.
  const Eigen::Vector3d ahead = c + 0.5 * T0.rotation().col(2);
  CHECK(s->observed_state(ahead) == VoxelState::Free);
  // Saved maps hold what the sensors saw only.
  const auto observed = m.observed_tree();
  CHECK(observed->search(behind.x(), behind.y(), behind.z()) == nullptr);
  CHECK(observed->search(ahead.x(), ahead.y(), ahead.z()) != nullptr);
  CHECK(observed->size() < m.tree().size());
  // ... and exactly what the sensors saw: every observed voxel of the working tree, same value.
  long checked = 0, same = 0;
  for_each_voxel(0.1, [&](const Eigen::Vector3d& q) {
    if (s->observed_state(q) == VoxelState::Unknown) return;
    ++checked;
    const octomap::OcTreeNode* a = observed->search(q.x(), q.y(), q.z());
    const octomap::OcTreeNode* b = m.tree().search(q.x(), q.y(), q.z());
    same += a && b && a->getLogOdds() == b->getLogOdds();
  });
  CHECK(checked > 5000);  // one frame
  CHECK(same == checked);
  // Once a later frame observes an assumed voxel, it is observed.
  OctomapMapper n(p);
  n.apply_clear_sphere(box_room::camera_pose(6, kFrames).translation());
  integrate(n, 6, 7);
  const Eigen::Isometry3d T6 = box_room::camera_pose(6, kFrames);
  const auto s6 = n.snapshot();
  CHECK(s6->observed_state(T6.translation() + 0.5 * T6.rotation().col(2)) == VoxelState::Free);

  OctomapParams bad;
  bad.clear_sphere_radius = -1;
  CHECK_THROWS_WITH(OctomapMapper(bad), Catch::Contains("clear sphere"));
}

namespace {
// How many leaves x has, and how many of them y holds with the same log-odds (found at the
// leaf's depth or above it: where y is pruned, its leaf covers x's deeper ones).
std::pair<long, long> leaves_found(const octomap::OcTree& x, const octomap::OcTree& y) {
  long leaves = 0, found = 0;
  for (auto it = x.begin_leafs(); it != x.end_leafs(); ++it, ++leaves) {
    const octomap::OcTreeNode* n = y.search(it.getKey(), it.getDepth());
    found += n && n->getLogOdds() == it->getLogOdds();
  }
  return {leaves, found};
}
}  // namespace

TEST_CASE("the distance field's mirror: the same tree as insertPointCloud, the same states as the tree", "[maps_octomap]") {
  // With the field on, the mapper runs insertPointCloud's steps itself and skips misses (hits) on
  // voxels at the lower (upper) clamp, and its snapshots answer states from the field. Against a mapper without
  // field (OctoMap's own insertPointCloud, snapshots from a copy of the tree), with the clear sphere.
  OctomapParams with_field, tree_only;
  with_field.clear_sphere_radius = tree_only.clear_sphere_radius = 1.0;
  tree_only.edt = false;
  OctomapMapper a(with_field), b(tree_only);
  const CameraInfo c = box_room::camera_info();
  std::size_t skipped = 0, hits_skipped = 0;
  for (int k = 0; k < 4 * kFrames; ++k) {  // four rounds of the path: free space saturates
    const Eigen::Isometry3d T = box_room::camera_pose(k % kFrames, kFrames);
    const IntegrationStats sa = a.integrate_depth(frames()[k % kFrames], c, T);
    skipped += sa.misses_skipped;
    hits_skipped += sa.hits_skipped;
    const IntegrationStats sb = b.integrate_depth(frames()[k % kFrames], c, T);
    CHECK(sb.misses_skipped == 0);
    CHECK(sb.hits_skipped == 0);
    a.apply_clear_sphere(T.translation());
    b.apply_clear_sphere(T.translation());
  }
  // Identical trees: every leaf of one is in the other with the same log-odds.
  const auto same_tree = [](const octomap::OcTree& x, const octomap::OcTree& y) {
    const auto [leaves, same] = leaves_found(x, y);
    CHECK(leaves > 10000);
    CHECK(same == leaves);
    CHECK(x.size() == y.size());
  };
  same_tree(a.tree(), b.tree());
  // ... and OctoMap's own insertPointCloud, without the clear sphere.
  OctomapParams plain_params;
  OctomapMapper plain(plain_params);
  octomap::OcTree reference(plain_params.resolution);
  for (int k = 0; k < 4 * kFrames; ++k) {
    const Eigen::Isometry3d T = box_room::camera_pose(k % kFrames, kFrames);
    plain.integrate_depth(frames()[k % kFrames], c, T);
    octomap::Pointcloud cloud;
    for (const Eigen::Vector3f& p : depth_to_world_points(frames()[k % kFrames], c, T)) cloud.push_back(p.x(), p.y(), p.z());
    const Eigen::Vector3d o = T.translation();
    reference.insertPointCloud(cloud, octomap::point3d(float(o.x()), float(o.y()), float(o.z())), plain_params.max_range,
                               false, true);
  }
  same_tree(plain.tree(), reference);
  same_tree(reference, plain.tree());
  CHECK(skipped > 10000);     // the path re-observes its free space
  CHECK(hits_skipped > 1000);  // ... and its surfaces
  const auto sa = a.snapshot(), sb = b.snapshot();
  CHECK(sa->tree() == nullptr);
  REQUIRE(sb->tree() != nullptr);
  long probes = 0, state_eq = 0, observed_eq = 0;
  for_each_voxel(0.1, [&](const Eigen::Vector3d& q) {
    ++probes;
    state_eq += sa->state(q) == sb->state(q);
    observed_eq += sa->observed_state(q) == sb->observed_state(q);
  });
  CHECK(state_eq == probes);
  CHECK(observed_eq == probes);
  // Rays: the field's voxel walk and OcTree::castRay hit the same voxel.
  long rays = 0, ray_eq = 0;
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d o = box_room::camera_pose(k % kFrames, kFrames).translation();
    const Eigen::Vector3d d(std::cos(0.7 * k), std::sin(0.7 * k), 0.3 * std::sin(1.3 * k));
    for (const bool unknown_blocks : {true, false}) {
      const auto ha = sa->raycast(o, d, 6.0, unknown_blocks), hb = sb->raycast(o, d, 6.0, unknown_blocks);
      ++rays;
      ray_eq += ha.has_value() == hb.has_value() && (!ha || (*ha - *hb).norm() < 1e-4);
    }
  }
  CHECK(ray_eq >= rays - 2);  // a ray through a voxel edge may step either way
}

TEST_CASE("lazy_eval with the distance field: the same leaves and the same answers, the tree unpruned", "[maps_octomap]") {
  // The online study's OctoMap options (docs/octomap.md) with and without lazy inner nodes.
  OctomapParams eager, lazy;
  for (OctomapParams* p : {&eager, &lazy}) {
    p->unknown_is_occupied = false;
    p->occupied_sphere_radius = 3.0;
    p->clear_sphere_radius = 1.0;
  }
  lazy.lazy_eval = true;
  OctomapMapper a(eager), b(lazy);
  const CameraInfo c = box_room::camera_info();
  for (int k = 0; k < 2 * kFrames; ++k) {
    const Eigen::Isometry3d T = box_room::camera_pose(k % kFrames, kFrames);
    a.integrate_depth(frames()[k % kFrames], c, T);
    b.integrate_depth(frames()[k % kFrames], c, T);
    a.apply_clear_sphere(T.translation());
    b.apply_clear_sphere(T.translation());
  }
  const auto sa = a.snapshot(), sb = b.snapshot();
  long probes = 0, same = 0;
  for_each_voxel(0.1, [&](const Eigen::Vector3d& q) {
    ++probes;
    const auto da = sa->distance(q), db = sb->distance(q);
    same += sa->state(q) == sb->state(q) && sa->observed_state(q) == sb->observed_state(q) &&
            da.has_value() == db.has_value() && (!da || da->distance == db->distance);
  });
  CHECK(probes > 10000);
  CHECK(same == probes);
  // Every leaf of each tree is found in the other with the same log-odds (a pruned leaf of the
  // eager tree is an inner node of the lazy one, whose value is then its children's).
  const auto leaves_in = [](const octomap::OcTree& x, const octomap::OcTree& y) {
    const auto [leaves, found] = leaves_found(x, y);
    CHECK(leaves > 10000);
    CHECK(found == leaves);
  };
  leaves_in(a.tree(), b.tree());
  leaves_in(b.tree(), a.tree());
  CHECK(b.tree().size() > a.tree().size());  // lazy: not pruned while inserting
}

TEST_CASE("hit weights from a depth image's confidence, as map.tsdf weighs its surface updates", "[maps_octomap]") {
  Image<float> depth(3, 2), conf(3, 2);
  const float z[6] = {1.0f, 0.0f, 2.0f, 3.0f, 4.0f, 5.0f};  // pixel 1 invalid: no point, no weight
  const float b[6] = {0.0f, 9.0f, 0.05f, 0.15f, std::nanf(""), -1.0f};
  std::copy(z, z + 6, depth.data());
  std::copy(b, b + 6, conf.data());
  const std::vector<float> w = depth_hit_weights(depth, conf, "laplace_scale", 0.05);
  REQUIRE(w.size() == 5);
  CHECK(w[0] == Approx(1.0));
  CHECK(w[1] == Approx(0.5));  // b = b0 halves the weight
  CHECK(w[2] == Approx(0.1));  // 1 / (1 + 3^2)
  CHECK(w[3] == 0.0f);         // NaN and negative scales weigh nothing
  CHECK(w[4] == 0.0f);
  const float c[6] = {0.5f, 0.0f, 2.0f, 0.25f, 0.0f, 1.0f};
  std::copy(c, c + 6, conf.data());
  CHECK(depth_hit_weights(depth, conf, "weight", 0.05) == std::vector<float>{0.5f, 1.0f, 0.25f, 0.0f, 1.0f});
  CHECK_THROWS_WITH(depth_hit_weights(depth, conf, "variance", 0.05), Catch::Contains("expected laplace_scale or weight"));
  CHECK_THROWS_WITH(depth_hit_weights(depth, Image<float>(2, 2), "weight", 0.05), Catch::Contains("2x2"));
}

TEST_CASE("weighted hits: a weak hit does not flip free space, a full one does, a null one is no hit", "[maps_octomap]") {
  // Rays from the origin along +x: two scans through x = 2 (misses there), then a hit at x = 2.
  OctomapParams p;
  p.max_range = 10.0;
  const Eigen::Vector3d origin(0.05, 0.05, 0.05);
  const auto row = [](double x) {
    std::vector<Eigen::Vector3f> pts;
    for (int j = 0; j < 5; ++j) pts.emplace_back(float(x), 0.05f + 0.1f * j, 0.05f);
    return pts;
  };
  const Eigen::Vector3d at_two(2.05, 0.25, 0.05);
  const auto state_after_hit = [&](float weight) {
    OctomapMapper m(p);
    m.integrate_points(row(3.05), origin);
    m.integrate_points(row(3.05), origin);  // log-odds at x = 2: 2 x logodds(0.4) = -0.81
    const std::vector<float> w(5, weight);
    const IntegrationStats st = m.integrate_points(row(2.05), origin, &w);
    CHECK(st.points == 5);
    return m.snapshot()->state(at_two);
  };
  CHECK(state_after_hit(1.0f) == VoxelState::Occupied);  // -0.81 + 0.85 > 0
  CHECK(state_after_hit(0.1f) == VoxelState::Free);      // -0.81 + 0.085
  CHECK(state_after_hit(0.0f) == VoxelState::Free);      // no hit at all
  // In unknown space a null-weight point only clears its ray.
  OctomapMapper fresh(p);
  const std::vector<float> none(5, 0.0f);
  fresh.integrate_points(row(2.05), origin, &none);
  CHECK(fresh.snapshot()->state(at_two) == VoxelState::Unknown);
  CHECK(fresh.snapshot()->state(Eigen::Vector3d(1.05, 0.25, 0.05)) == VoxelState::Free);
  const std::vector<float> wrong(3, 1.0f);
  CHECK_THROWS_WITH(fresh.integrate_points(row(2.05), origin, &wrong), Catch::Contains("3 for 5 points"));
}
