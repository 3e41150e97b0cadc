// TSDF / ESDF accuracy on analytic scenes, incremental vs batch ESDF, unknown handling,
// snapshot immutability, confidence weighting, and the integration's shortcuts (grid_floor, the
// per-pixel ray cache, the band's block marking), distance()'s one-block lookup and the lower
// wavefront's current keys.
#include <catch2/catch.hpp>
#include <optional>
#include <set>
#include <tuple>

#include "augplan/maps/map_io.hpp"
#include "augplan/maps/map_snapshot.hpp"
#include "augplan/rng.hpp"
#include "augplan/maps/tsdf_esdf_mapper.hpp"
#include "scenes.hpp"

using namespace augplan;
using namespace augplan::maps;
using namespace maps_test;

namespace {

struct Errors {
  double tsdf_rmse = 0, esdf_rmse = 0;
  std::size_t n_tsdf = 0, n_esdf = 0;
};

Errors errors(const MapSnapshot& m, const Sdf& sdf) {
  Errors e;
  const double vs = m.info().voxel_size, trunc = m.info().truncation, max_d = m.info().max_distance;
  for (const auto& [b, p] : m.blocks()) {
    for (int i = 0; i < kVoxelsPerBlock; ++i) {
      const Eigen::Vector3d c = centre(b.x * 8 + i % 8, b.y * 8 + (i / 8) % 8, b.z * 8 + i / 64, vs);
      const double exact = sdf(c);
      if (p.tsdf && p.tsdf->voxels[i].weight >= m.info().min_weight && std::abs(exact) < trunc) {
        e.tsdf_rmse += std::pow(p.tsdf->voxels[i].distance - exact, 2);
        ++e.n_tsdf;
      }
      if (p.esdf && (p.esdf->flags[i] & kEsdfObserved) && !(p.esdf->flags[i] & kEsdfHallucinated) && exact > 0) {
        e.esdf_rmse += std::pow(p.esdf->distance[i] - std::min(exact, max_d), 2);
        ++e.n_esdf;
      }
    }
  }
  e.tsdf_rmse = std::sqrt(e.tsdf_rmse / std::max<std::size_t>(1, e.n_tsdf));
  e.esdf_rmse = std::sqrt(e.esdf_rmse / std::max<std::size_t>(1, e.n_esdf));
  return e;
}

void fuse(TsdfEsdfMapper& m, const Sdf& sdf, const std::vector<Eigen::Isometry3d>& poses, bool esdf_every_frame = true) {
  const Camera cam;
  for (const auto& T : poses) {
    const auto depth = render(sdf, cam, T);
    m.integrate_depth(frame(depth, cam, T));
    if (esdf_every_frame) m.update_esdf(std::nullopt);
  }
}

/// Integrates one frame whose confidence is Laplace scale `b` (m per pixel; null: none).
template <class Depth>
void integrate_laplace(TsdfEsdfMapper& m, const Depth& depth, const Camera& cam, const Eigen::Isometry3d& T,
                       const float* b) {
  DepthFrame f = frame(depth, cam, T);
  f.confidence = b;
  f.confidence_kind = b ? DepthFrame::ConfidenceKind::LaplaceScale : DepthFrame::ConfidenceKind::None;
  m.integrate_depth(f);
}

}  // namespace

TEST_CASE("TSDF and ESDF of analytic scenes are within 2 voxels of the exact SDF", "[maps][accuracy]") {
  struct Case {
    const char* name;
    Sdf sdf;
    double vs;
  };
  const std::vector<Case> cases = {{"box room", room_sdf, 0.1},
                                   {"sphere", sphere_scene, 0.1},
                                   {"cylinder", cylinder_scene, 0.05},
                                   {"box room", room_sdf, 0.2}};
  for (const auto& c : cases) {
    TsdfEsdfMapper m(config(c.vs));
    fuse(m, c.sdf, loop_poses(8));
    const Errors e = errors(*m.snapshot(), c.sdf);
    INFO(c.name << " at " << c.vs << " m: TSDF RMSE " << e.tsdf_rmse << " over " << e.n_tsdf << ", ESDF RMSE "
                << e.esdf_rmse << " over " << e.n_esdf);
    CHECK(e.n_tsdf > 1000);
    CHECK(e.n_esdf > 1000);
    CHECK(e.tsdf_rmse < 2 * c.vs);
    CHECK(e.esdf_rmse < 2 * c.vs);
    // Tighter than the requirement on the simplest scene (regression guard).
    if (std::string(c.name) == "box room" && c.vs == 0.1) {
      CHECK(e.tsdf_rmse < 0.5 * c.vs);
    }
  }
}

TEST_CASE("incremental ESDF equals a batch recomputation", "[maps][esdf]") {
  TsdfEsdfMapper m(config(0.1));
  // Frames of a scene that changes: the sphere moves away, which raises distances.
  auto poses = loop_poses(6);
  fuse(m, sphere_scene, poses);
  fuse(m, [](const Eigen::Vector3d& p) { return std::min(room_sdf(p), (p - Eigen::Vector3d(-0.9, -0.6, 1.0)).norm() - 0.4); },
       poses);
  const auto inc = m.snapshot();
  m.recompute_esdf();
  const auto batch = m.snapshot();
  double max_diff = 0;
  std::size_t n = 0;
  for (const auto& [b, p] : batch->blocks()) {
    if (!p.esdf) continue;
    const auto& q = inc->blocks().at(b);
    if (!q.esdf) {  // never dirty (allocated, nothing integrated): batch must have nothing either
      for (int i = 0; i < kVoxelsPerBlock; ++i) REQUIRE_FALSE(p.esdf->flags[i] & kEsdfObserved);
      continue;
    }
    for (int i = 0; i < kVoxelsPerBlock; ++i) {
      REQUIRE((p.esdf->flags[i] & kEsdfObserved) == (q.esdf->flags[i] & kEsdfObserved));
      if (!(p.esdf->flags[i] & kEsdfObserved)) continue;
      max_diff = std::max(max_diff, double(std::abs(p.esdf->distance[i] - q.esdf->distance[i])));
      ++n;
    }
  }
  INFO("max |incremental - batch| = " << max_diff << " m over " << n << " voxels");
  CHECK(n > 10000);
  CHECK(max_diff <= 1e-3 + 1e-6);
}

TEST_CASE("unknown space stays unknown, carving frees, the occupied sphere adds obstacles", "[maps][unknown]") {
  const Camera cam;
  const Eigen::Isometry3d T = look({0, 0, 1.2}, 0.0, 0.0);  // looking at the +x wall, 2 m away
  const auto depth = render(room_sdf, cam, T);

  // Without the occupied sphere.
  TsdfEsdfMapper plain(config(0.1));
  plain.integrate_depth(frame(depth, cam, T));
  plain.update_esdf(T.translation());
  const auto p = plain.snapshot();
  // Carved free space between the camera and the wall, occupied just behind the surface.
  CHECK(p->state({1.0, 0.0, 1.2}) == VoxelState::Free);
  CHECK(p->state({2.05, 0.0, 1.2}) == VoxelState::Occupied);
  const auto d = p->distance({1.0, 0.0, 1.2});
  REQUIRE(d);
  CHECK(d->distance == Approx(1.0).margin(0.1));
  CHECK(d->gradient.x() < -0.9);  // away from the wall at +x
  // Behind the camera nothing was seen: unknown, no distance, and rays do not pass it.
  CHECK(p->state({-0.7, 0.0, 1.2}) == VoxelState::Unknown);
  CHECK_FALSE(p->distance({-0.7, 0.0, 1.2}));
  const auto hit = p->raycast({0.5, 0, 1.2}, {1, 0, 0}, 5.0, true);
  REQUIRE(hit);
  CHECK(hit->x() == Approx(2.0).margin(0.1));
  const auto back = p->raycast({0.5, 0, 1.2}, {-1, 0, 0}, 5.0, true);
  REQUIRE(back);
  CHECK(back->x() < 0.5);
  CHECK(back->x() > -0.1);  // the unobserved voxels beside the camera
  CHECK_FALSE(p->raycast({0.5, 0, 1.2}, {-1, 0, 0}, 5.0, false));  // nothing occupied behind

  // With a 1 m occupied sphere: unknown voxels near the camera become obstacles with a distance,
  // unknown voxels farther away stay unknown.
  MapperConfig c = config(0.1);
  c.occupied_sphere_radius = 1.0;
  TsdfEsdfMapper m(c);
  m.integrate_depth(frame(depth, cam, T));
  m.update_esdf(T.translation());
  const auto s = m.snapshot();
  CHECK(s->state({-0.7, 0.0, 1.2}) == VoxelState::Occupied);
  REQUIRE(s->distance({-0.7, 0.0, 1.2}));
  CHECK(s->distance({-0.7, 0.0, 1.2})->distance < 0);
  CHECK(s->state({-1.5, 0.0, 1.2}) == VoxelState::Unknown);
  CHECK_FALSE(s->distance({-1.5, 0.0, 1.2}));
  CHECK(s->state({1.0, 0.0, 1.2}) == VoxelState::Free);  // observed space is not touched
  // observed_state reports what the sensor saw: the hallucinated sphere is not a measurement.
  CHECK(s->observed_state({-0.7, 0.0, 1.2}) == VoxelState::Unknown);
  CHECK(s->observed_state({-1.5, 0.0, 1.2}) == VoxelState::Unknown);
  CHECK(s->observed_state({1.0, 0.0, 1.2}) == VoxelState::Free);
  // Free space now also sees the hallucinated obstacles: distances can only shrink.
  CHECK(s->distance({1.0, 0.0, 1.2})->distance <= d->distance + 1e-6);
}

TEST_CASE("a snapshot does not change when more frames are integrated", "[maps][snapshot]") {
  TsdfEsdfMapper m(config(0.1));
  const auto poses = loop_poses(6);
  fuse(m, sphere_scene, {poses[0]});
  const auto first = m.snapshot();
  const std::string before = serialize_map(*first);
  fuse(m, sphere_scene, {poses.begin() + 1, poses.end()});
  const auto later = m.snapshot();
  CHECK(serialize_map(*first) == before);
  CHECK(serialize_map(*later) != before);
  CHECK(later->block_count() > first->block_count());
}

TEST_CASE("confidence scales the integration weight", "[maps][confidence]") {
  const Camera cam;
  const Eigen::Isometry3d T = look({0, 0, 1.2}, 0.0, 0.0);
  const auto depth = render(room_sdf, cam, T);
  const Eigen::Vector3d probe(1.95, 0.0, 1.25);  // in the band in front of the wall
  auto weight_with = [&](const float* conf, DepthFrame::ConfidenceKind kind, ConfidenceMode mode) {
    MapperConfig c = config(0.1);
    c.confidence_mode = mode;
    c.confidence_b0 = 0.05;
    TsdfEsdfMapper m(c);
    DepthFrame f = frame(depth, cam, T);
    f.confidence = conf;
    f.confidence_kind = kind;
    m.integrate_depth(f);
    const auto s = m.snapshot();
    const auto* v = s->tsdf_voxel(grid_floor(probe.x(), 10), grid_floor(probe.y(), 10), grid_floor(probe.z(), 10));
    REQUIRE(v);
    return double(v->weight);
  };
  const std::vector<float> b(depth.size(), 0.05f), w(depth.size(), 0.25f);
  const double w0 = weight_with(nullptr, DepthFrame::ConfidenceKind::None, ConfidenceMode::ScaleWeight);
  CHECK(w0 == Approx(1.0 / (2.0 * 2.0)).epsilon(0.1));  // 1 / z^2 at 2 m
  CHECK(weight_with(b.data(), DepthFrame::ConfidenceKind::LaplaceScale, ConfidenceMode::ScaleWeight) == Approx(w0 * 0.5));
  CHECK(weight_with(w.data(), DepthFrame::ConfidenceKind::Weight, ConfidenceMode::ScaleWeight) == Approx(w0 * 0.25));
  CHECK(weight_with(b.data(), DepthFrame::ConfidenceKind::LaplaceScale, ConfidenceMode::Ignore) == Approx(w0));
}

TEST_CASE("an uncertain prediction still carves the free space well in front of it", "[maps][confidence]") {
  const Camera cam;
  const Eigen::Isometry3d T = look({0, 0, 1.2}, 0.0, 0.0);
  const auto depth = render(room_sdf, cam, T);  // the wall at x = 2 m
  const std::vector<float> b(depth.size(), 0.5f);  // a far-range network prediction: b = 0.5 m
  auto weight_at = [&](const Eigen::Vector3d& probe, const float* conf, bool free_space) {
    MapperConfig c = config(0.1);
    c.confidence_b0 = 0.05;
    c.confidence_free_space = free_space;
    TsdfEsdfMapper m(c);
    integrate_laplace(m, depth, cam, T, conf);
    const auto s = m.snapshot();
    const auto* v = s->tsdf_voxel(grid_floor(probe.x(), 10), grid_floor(probe.y(), 10), grid_floor(probe.z(), 10));
    REQUIRE(v);
    return double(v->weight);
  };
  const Eigen::Vector3d free_probe(0.55, 0.0, 1.25), band_probe(1.95, 0.0, 1.25);
  const double w_free = weight_at(free_probe, nullptr, true), w_band = weight_at(band_probe, nullptr, true);
  const double surface_factor = 1.0 / (1.0 + 10.0 * 10.0);  // 1 / (1 + (b / b0)^2)
  // 1.15 m in front of the band: P(surface beyond the band) = 1 - exp(-1.15 / 0.5) / 2 = 0.95.
  CHECK(weight_at(free_probe, b.data(), true) == Approx(w_free * 0.95).epsilon(0.03));
  CHECK(weight_at(free_probe, b.data(), false) == Approx(w_free * surface_factor));
  // The surface band keeps the precision weight either way.
  CHECK(weight_at(band_probe, b.data(), true) == Approx(w_band * surface_factor));
}

TEST_CASE("surface_scale reports b, and esdf_uncertainty_scales moves only uncertain surfaces k b nearer in the ESDF", "[maps][confidence][esdf]") {
  const Camera cam;
  const Eigen::Isometry3d T = look({0, 0, 1.2}, 0.0, 0.0);  // image right (u > cx) looks toward -y
  const auto depth = render(room_sdf, cam, T);              // the wall at x = 2 m
  // The left half measured (b = 0), the right half predicted with b = 0.1 m.
  std::vector<float> b(depth.size(), 0.0f);
  for (int v = 0; v < cam.height; ++v)
    for (int u = cam.width / 2; u < cam.width; ++u) b[std::size_t(v) * cam.width + u] = 0.1f;
  struct Probe {
    std::optional<float> esdf;
    float tsdf_at_wall;
    std::uint8_t scale_at_wall;
    std::optional<double> surface_scale;  // MapQuery::surface_scale at the wall
    std::optional<double> scale_in_free;  // ... in free space far from it
  };
  auto run = [&](double k, const float* conf, const Eigen::Vector3d& probe) {
    MapperConfig c = config(0.1);
    c.esdf_uncertainty_scales = k;
    TsdfEsdfMapper m(c);
    integrate_laplace(m, depth, cam, T, conf);
    m.update_esdf(std::nullopt);
    const auto s = m.snapshot();
    const Eigen::Vector3d wall(1.95, probe.y(), probe.z());
    const auto* v = s->tsdf_voxel(grid_floor(wall.x(), 10), grid_floor(wall.y(), 10), grid_floor(wall.z(), 10));
    REQUIRE(v);
    return Probe{s->esdf_value(grid_floor(probe.x(), 10), grid_floor(probe.y(), 10), grid_floor(probe.z(), 10)),
                 v->distance, v->scale, s->surface_scale(wall), s->surface_scale({1.0, probe.y(), probe.z()})};
  };
  const Eigen::Vector3d measured_side(1.55, 0.5, 1.25), predicted_side(1.55, -0.5, 1.25);
  for (const auto& probe : {measured_side, predicted_side}) {
    const Probe off = run(0.0, b.data(), probe), on = run(1.0, b.data(), probe), none = run(1.0, nullptr, probe);
    REQUIRE(off.esdf);
    REQUIRE(on.esdf);
    REQUIRE(none.esdf);
    CHECK(*off.esdf == Approx(0.45).margin(0.1));
    CHECK(on.tsdf_at_wall == off.tsdf_at_wall);  // the TSDF is not moved
    CHECK(*none.esdf == *off.esdf);               // depth without confidence: b = 0
    CHECK(none.scale_at_wall == 0);
    CHECK(none.surface_scale == 0.0);
    CHECK_FALSE(on.scale_in_free);                // 1 m in front of the wall: beyond the band
    CHECK(off.scale_at_wall == on.scale_at_wall);  // kept whatever k (MapQuery::surface_scale)
    if (probe.y() > 0) {
      CHECK(on.scale_at_wall == 0);
      CHECK(on.surface_scale == 0.0);
      CHECK(*on.esdf == *off.esdf);
    } else {
      CHECK(on.scale_at_wall == 50);  // 0.1 m in 2 mm steps
      REQUIRE(on.surface_scale);
      CHECK(*on.surface_scale == Approx(0.1));
      CHECK(*on.esdf == Approx(*off.esdf - 0.1f).margin(1e-4));
    }
  }
  // Saturation: b = 1 m counts as 0.51 m.
  const std::vector<float> far_b(depth.size(), 1.0f);
  const Probe off = run(0.0, far_b.data(), predicted_side), on = run(2.0, far_b.data(), predicted_side);
  CHECK(on.scale_at_wall == 255);
  CHECK(*on.esdf == Approx(*off.esdf - 2.0f * 0.51f).margin(1e-4));
  MapperConfig bad = config(0.1);
  bad.esdf_uncertainty_scales = -1;
  CHECK_THROWS_WITH(bad.validate(), Catch::Contains("esdf_uncertainty_scales"));
}

TEST_CASE("snapshot: voxel lookups answer the same through the dense block index and the hash", "[maps]") {
  // Three blocks; with the third one 2000 blocks away on each axis the bounding box has 8e9
  // cells, so that snapshot looks blocks up by hash (a map gone astray), the other by array.
  auto block = [](float d) {
    auto e = std::make_shared<EsdfBlock>();
    auto t = std::make_shared<TsdfBlock>();
    for (int i = 0; i < kVoxelsPerBlock; ++i) {
      e->distance[i] = d + 0.001f * i;
      e->flags[i] = kEsdfObserved;
      t->voxels[i].distance = 0.2f;
      t->voxels[i].weight = 1.0f;
    }
    return BlockPair{t, e};
  };
  MapInfo info;
  info.voxel_size = 0.1;
  BlockMap near_blocks;
  near_blocks[BlockIndex{0, 0, 0}] = block(1.0f);
  near_blocks[BlockIndex{-1, 2, 1}] = block(2.0f);
  BlockMap far_blocks = near_blocks;
  far_blocks[BlockIndex{2000, 2000, 2000}] = block(3.0f);
  const MapSnapshot dense(info, near_blocks), hashed(info, far_blocks);
  for (const MapSnapshot* s : {&dense, &hashed}) {
    CHECK(s->esdf_value(3, 4, 5) == Approx(1.0 + 0.001 * local_index(3, 4, 5)));
    CHECK(s->esdf_value(-8 + 7, 16, 8) == Approx(2.0 + 0.001 * local_index(7, 0, 0)));
    CHECK(s->tsdf_voxel(-1, 16, 8) != nullptr);
    CHECK(!s->esdf_value(8, 0, 0));          // block (1, 0, 0): inside the box, not allocated
    CHECK(!s->esdf_value(-9, 0, 0));         // outside the box
    CHECK(!s->esdf_value(0, 0, 1 << 30));    // far outside: no overflow
    CHECK(s->voxel_state(0, 0, 0) == VoxelState::Free);
    CHECK(s->state(Eigen::Vector3d(-1e6, 0, 0)) == VoxelState::Unknown);
  }
  CHECK(hashed.esdf_value(16000, 16000, 16000) == Approx(3.0));
  CHECK(!dense.esdf_value(16000, 16000, 16000));
}

TEST_CASE("grid_floor is floor for indices in int's range", "[maps]") {
  Rng rng(3);
  for (int k = 0; k < 200000; ++k) {
    const double c = rng.uniform(-1e4, 1e4) * (k % 3 == 0 ? 1e-3 : 1.0);
    const double inv = k % 2 ? 10.0 : 1.0 / 0.8;
    REQUIRE(grid_floor(c, inv) == static_cast<int>(std::floor(c * inv)));
  }
  for (double c : {-2.0, -1.0, -0.5, -0.0, 0.0, 0.5, 1.0, 2.0, -1e-300, 1e-300, 2147483646.5, -2147483647.5})
    CHECK(grid_floor(c, 1.0) == static_cast<int>(std::floor(c)));
}

TEST_CASE("integration follows a change of intrinsics (per-pixel rays are not reused stale)", "[maps]") {
  // Mapper b first integrates a frame of other intrinsics far from the room, then the same
  // frame as mapper a: the voxels of the room must come out bit for bit as a's.
  const Camera cam;
  const Eigen::Isometry3d T = loop_poses(6)[1];
  const auto depth = render(sphere_scene, cam, T);
  TsdfEsdfMapper a(config(0.1)), b(config(0.1));
  Camera other;
  other.width = 64, other.height = 48, other.f = 50, other.cx = 31.5, other.cy = 23.5;
  const std::vector<float> flat(static_cast<std::size_t>(other.width) * other.height, 2.0f);
  b.integrate_depth(frame(flat, other, look({100, 100, 1}, 0.0)));
  const IntegrationStats st = a.integrate_depth(frame(depth, cam, T));
  b.integrate_depth(frame(depth, cam, T));
  INFO("voxels updated " << st.voxels_updated);
  const auto sa = a.snapshot(), sb = b.snapshot();
  std::size_t compared = 0;
  for (const auto& [idx, p] : sa->blocks()) {
    const auto it = sb->blocks().find(idx);
    REQUIRE(it != sb->blocks().end());
    for (int i = 0; i < kVoxelsPerBlock; ++i) {
      REQUIRE(p.tsdf->voxels[i].distance == it->second.tsdf->voxels[i].distance);
      REQUIRE(p.tsdf->voxels[i].weight == it->second.tsdf->voxels[i].weight);
      compared += p.tsdf->voxels[i].weight > 0;
    }
  }
  CHECK(compared > 4000);
}

TEST_CASE("snapshot: distance() interpolates the eight voxels around the point, in a block and across its faces",
          "[maps]") {
  TsdfEsdfMapper m(config(0.1));
  fuse(m, sphere_scene, loop_poses(6));
  const auto s = m.snapshot();
  Rng rng(11);
  int inside_block = 0, across = 0;
  for (int k = 0; k < 20000; ++k) {
    const Eigen::Vector3d p(rng.uniform(-1.9, 1.9), rng.uniform(-1.9, 1.9), rng.uniform(0.1, 2.4));
    const Eigen::Vector3d g = p * (1.0 / 0.1) - Eigen::Vector3d::Constant(0.5);  // as distance() does
    const int x0 = static_cast<int>(std::floor(g.x())), y0 = static_cast<int>(std::floor(g.y())),
              z0 = static_cast<int>(std::floor(g.z()));
    double c[8];
    bool all = true;
    for (int i = 0; i < 8 && all; ++i) {
      const auto v = s->esdf_value(x0 + (i & 1), y0 + ((i >> 1) & 1), z0 + ((i >> 2) & 1));
      all = v.has_value();
      if (all) c[i] = *v;
    }
    const auto d = s->distance(p);
    if (!all) continue;
    REQUIRE(d);
    const Eigen::Vector3d f = g - Eigen::Vector3d(x0, y0, z0);
    auto lerp = [](double a, double b, double t) { return a + (b - a) * t; };
    const double expect = lerp(lerp(lerp(c[0], c[1], f.x()), lerp(c[2], c[3], f.x()), f.y()),
                               lerp(lerp(c[4], c[5], f.x()), lerp(c[6], c[7], f.x()), f.y()), f.z());
    REQUIRE(d->distance == Approx(expect).margin(1e-12));
    const bool one_block = local_of(x0) < kVoxelsPerSide - 1 && local_of(y0) < kVoxelsPerSide - 1 &&
                           local_of(z0) < kVoxelsPerSide - 1;
    (one_block ? inside_block : across) += 1;
  }
  CHECK(inside_block > 3000);
  CHECK(across > 1500);
}

TEST_CASE("integration allocates exactly the blocks of every pixel's truncation band", "[maps]") {
  // Without carving only the band is marked: the blocks of r - truncation, r and r + truncation
  // along each pixel's ray. Brute force with std::floor over every pixel of three frames.
  MapperConfig c = config(0.1);
  c.carving = false;
  TsdfEsdfMapper m(c);
  const Camera cam;
  std::set<std::tuple<int, int, int>> expect;
  const double bs = 0.1 * kVoxelsPerSide;
  for (const auto& T : loop_poses(3)) {
    const auto depth = render(sphere_scene, cam, T);
    m.integrate_depth(frame(depth, cam, T));
    for (int v = 0; v < cam.height; ++v)
      for (int u = 0; u < cam.width; ++u) {
        const double d = depth[v * cam.width + u];
        if (!(d > 0)) continue;
        const Eigen::Vector3d ray((u - cam.cx) / cam.f, (v - cam.cy) / cam.f, 1.0);
        const double r = d * ray.norm();
        if (r < c.min_ray_length || r > c.max_ray_length) continue;
        const Eigen::Vector3d dir = T.linear() * ray.normalized();
        for (double s : {r - c.truncation, r, r + c.truncation}) {
          const Eigen::Vector3d p = T.translation() + dir * s;
          expect.emplace(static_cast<int>(std::floor(p.x() / bs)), static_cast<int>(std::floor(p.y() / bs)),
                         static_cast<int>(std::floor(p.z() / bs)));
        }
      }
  }
  const auto snap = m.snapshot();
  std::set<std::tuple<int, int, int>> got;
  for (const auto& [b, p] : snap->blocks()) got.emplace(b.x, b.y, b.z);
  CHECK(expect.size() > 40);
  CHECK(got == expect);
}

TEST_CASE("the lower wavefront expands a voxel again only when a shorter path reaches it later", "[maps][esdf]") {
  // A voxel left waiting in the queue under a stale (too large) key is expanded late: it then
  // improves neighbours that were expanded before it, and they expand again. Re-queued under its
  // current key it is expanded in order. Counted over frames of a scene that changes (the sphere
  // moves away, which raises distances): incremental updates, not only fresh space.
  TsdfEsdfMapper m(config(0.1));
  const Camera cam;
  std::size_t lowered = 0, changed = 0;
  const Sdf moved = [](const Eigen::Vector3d& p) {
    return std::min(room_sdf(p), (p - Eigen::Vector3d(-0.9, -0.6, 1.0)).norm() - 0.4);
  };
  for (const Sdf& sdf : {Sdf(sphere_scene), moved})
    for (const auto& T : loop_poses(6)) {
      const auto depth = render(sdf, cam, T);
      m.integrate_depth(frame(depth, cam, T));
      const EsdfStats st = m.update_esdf(std::nullopt);
      lowered += st.lowered;
      changed += st.voxels_changed;
    }
  INFO("expanded " << lowered << " times for " << changed << " changed voxels");
  CHECK(changed > 10000);
  // Measured: 1.196 expansions per changed voxel; 1.299 with the stale keys.
  CHECK(lowered * 4 < changed * 5);
}
