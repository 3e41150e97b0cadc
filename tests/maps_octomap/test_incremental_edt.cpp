// IncrementalEdt against a brute-force Euclidean distance transform: from scratch, after
// obstacles are added and removed, with unknown space as obstacles, and its copy-on-write views.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "augplan/maps_octomap/incremental_edt.hpp"

using namespace augplan::maps_octomap;

namespace {

// A 40 x 36 x 12 voxel region starting at a negative corner (chunk indices below zero too).
const VoxelIndex kLo(-17, -9, -3);
const VoxelIndex kSize(40, 36, 12);
constexpr double kRes = 0.1, kMax = 1.5;  // 15 voxels

struct Region {
  std::vector<Occupancy> state = std::vector<Occupancy>(kSize.prod(), Occupancy::Free);
  Occupancy& at(const VoxelIndex& v) { return state[((v.z() * kSize.y()) + v.y()) * kSize.x() + v.x()]; }
};

template <class F>
void for_each(F&& f) {
  for (int z = 0; z < kSize.z(); ++z)
    for (int y = 0; y < kSize.y(); ++y)
      for (int x = 0; x < kSize.x(); ++x) f(VoxelIndex(x, y, z));
}

// Exact distance (m, clamped) from voxel v to the nearest obstacle of the region; outside the
// region is an obstacle when `outside_is_obstacle`.
double exact(Region& r, const VoxelIndex& v, bool outside_is_obstacle) {
  double best = kMax / kRes;
  if (outside_is_obstacle)
    for (int a = 0; a < 3; ++a) best = std::min({best, double(v[a] + 1), double(kSize[a] - v[a])});
  for_each([&](const VoxelIndex& o) {
    if (r.at(o) == Occupancy::Occupied) best = std::min(best, (o - v).cast<double>().norm());
  });
  return std::min(best * kRes, kMax);
}

struct Errors {
  long n = 0, exact = 0;
  double max = 0.0;
};

Errors compare(const DistanceField& f, Region& r, bool outside_is_obstacle) {
  Errors e;
  for_each([&](const VoxelIndex& v) {
    if (r.at(v) != Occupancy::Free) return;
    const auto d = f.distance(kLo + v);
    REQUIRE(d);
    const double err = std::abs(*d - exact(r, v, outside_is_obstacle));
    ++e.n;
    e.exact += err < 1e-5;
    e.max = std::max(e.max, err);
  });
  return e;
}

void load(IncrementalEdt& edt, Region& r) {
  for_each([&](const VoxelIndex& v) { edt.set(kLo + v, r.at(v)); });
}

}  // namespace

TEST_CASE("incremental EDT: from scratch and after changes, as the exact transform", "[maps_octomap]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Region r;
  for (auto& s : r.state) s = u(rng) < 0.01 ? Occupancy::Occupied : Occupancy::Free;
  // A wall with a door, so that distances bend around it.
  for_each([&](const VoxelIndex& v) {
    if (v.x() == 20 && !(v.y() > 14 && v.y() < 20 && v.z() < 9)) r.at(v) = Occupancy::Occupied;
  });
  IncrementalEdt edt(kRes, kMax, false);
  load(edt, r);
  edt.update();
  const auto first = edt.field();
  const Errors e0 = compare(*first, r, false);
  std::printf("[incremental EDT, scratch] %ld free voxels, %.4f exact, max error %.4f m\n", e0.n,
              double(e0.exact) / e0.n, e0.max);
  CHECK(e0.n > 15000);
  CHECK(e0.exact >= 0.98 * e0.n);   // the brushfire's nearest-obstacle propagation is almost exact
  CHECK(e0.max < 0.5 * kRes);        // and never off by half a voxel

  // Remove a third of the obstacles (the door widens), add new ones; only those voxels are set.
  Region before = r;
  for_each([&](const VoxelIndex& v) {
    if (r.at(v) == Occupancy::Occupied && u(rng) < 0.33) r.at(v) = Occupancy::Free;
    else if (r.at(v) == Occupancy::Free && u(rng) < 0.005) r.at(v) = Occupancy::Occupied;
  });
  long changed = 0;
  for_each([&](const VoxelIndex& v) {
    if (r.at(v) != before.at(v)) edt.set(kLo + v, r.at(v)), ++changed;
  });
  edt.update();
  const Errors e1 = compare(*edt.field(), r, false);
  std::printf("[incremental EDT, %ld changes] %.4f exact, max error %.4f m\n", changed, double(e1.exact) / e1.n, e1.max);
  CHECK(changed > 200);
  CHECK(e1.exact >= 0.98 * e1.n);
  CHECK(e1.max < 0.5 * kRes);

  // No bit of the update in progress is left in the voxels.
  long transient = 0;
  const auto now = edt.field();  // held: a range over a temporary's member would dangle
  for (const auto& [c, chunk] : now->chunks)
    for (const std::uint8_t f : chunk->flags) transient += (f & (DistanceChunk::kRaise | DistanceChunk::kQueued)) != 0;
  CHECK(transient == 0);

  // The view taken before the changes still answers the old field (copy-on-write).
  const Errors e_old = compare(*first, before, false);
  CHECK(e_old.exact == e0.exact);
  CHECK(e_old.max == e0.max);
}

TEST_CASE("incremental EDT: unknown space, allocated or not, is an obstacle when asked", "[maps_octomap]") {
  // Only the region's voxels are ever set: everything around it is unallocated, i.e. unknown.
  Region r;
  for_each([&](const VoxelIndex& v) {
    if (v.y() == 10 && v.x() < 30) r.at(v) = Occupancy::Occupied;
  });
  IncrementalEdt edt(kRes, kMax, true);
  load(edt, r);
  edt.update();
  const Errors e = compare(*edt.field(), r, true);
  std::printf("[incremental EDT, unknown as obstacle] %.4f exact, max error %.4f m\n", double(e.exact) / e.n, e.max);
  CHECK(e.exact >= 0.98 * e.n);
  CHECK(e.max < 0.5 * kRes);
  // A voxel on the region's face is one voxel from the unknown beyond it.
  CHECK(*edt.field()->distance(kLo + VoxelIndex(5, 20, 0)) == Approx(kRes));
  // Without the option the same voxel is as far as the wall.
  IncrementalEdt open(kRes, kMax, false);
  load(open, r);
  open.update();
  CHECK(*open.field()->distance(kLo + VoxelIndex(5, 20, 0)) == Approx(1.0));
  // Unknown voxels inside allocated chunks count as obstacles too.
  IncrementalEdt partial(kRes, kMax, true);
  load(partial, r);
  partial.set(kLo + VoxelIndex(20, 25, 6), Occupancy::Unknown);
  partial.update();
  CHECK(*partial.field()->distance(kLo + VoxelIndex(20, 27, 6)) == Approx(2 * kRes));
  CHECK(partial.field()->occupancy(kLo + VoxelIndex(20, 25, 6)) == Occupancy::Unknown);
  CHECK_FALSE(partial.field()->distance(VoxelIndex(500, 0, 0)));  // never observed: no distance
}

TEST_CASE("incremental EDT without distances through unknown space (voxblox's ESDF meaning)", "[maps_octomap]") {
  // A wall at y = 10 (x < 30) and an unknown slab at y = 11..14 across the whole region: beyond
  // the slab, the wall is reachable only through unknown space (around the region is never set).
  Region r;
  for_each([&](const VoxelIndex& v) {
    if (v.y() == 10 && v.x() < 30) r.at(v) = Occupancy::Occupied;
    if (v.y() >= 11 && v.y() <= 14) r.at(v) = Occupancy::Unknown;
  });
  const VoxelIndex beyond = kLo + VoxelIndex(5, 20, 5), in_slab = kLo + VoxelIndex(5, 12, 5);
  IncrementalEdt through(kRes, kMax, false, true), known_only(kRes, kMax, false, false);
  load(through, r);
  load(known_only, r);
  through.update();
  known_only.update();
  CHECK(*through.field()->distance(beyond) == Approx(1.0));  // 10 voxels, straight through the slab
  CHECK(*through.field()->distance(in_slab) == Approx(0.2));
  CHECK(*known_only.field()->distance(beyond) == Approx(kMax));  // no known path: nothing within the clamp
  CHECK_FALSE(known_only.field()->distance(in_slab));            // unknown voxels hold no distance
  CHECK(*known_only.field()->distance(kLo + VoxelIndex(5, 7, 5)) == Approx(0.3));  // the wall's own side
  // The slab observed free: its neighbours lower into it, and beyond it the exact transform again.
  for_each([&](const VoxelIndex& v) {
    if (r.at(v) == Occupancy::Unknown) {
      r.at(v) = Occupancy::Free;
      known_only.set(kLo + v, Occupancy::Free);
    }
  });
  known_only.update();
  const Errors e = compare(*known_only.field(), r, false);
  std::printf("[incremental EDT, known space only] after observing: %.4f exact, max error %.4f m\n",
              double(e.exact) / e.n, e.max);
  CHECK(e.exact >= 0.98 * e.n);
  CHECK(e.max < 0.5 * kRes);
  CHECK(*known_only.field()->distance(beyond) == Approx(1.0));
  // A voxel set back to unknown drops its distance.
  known_only.set(in_slab, Occupancy::Unknown);
  known_only.update();
  CHECK_FALSE(known_only.field()->distance(in_slab));
}

TEST_CASE("incremental EDT: a chunk allocated next to known obstacles gets their distances", "[maps_octomap]") {
  IncrementalEdt edt(kRes, kMax, false);
  for (int x = 0; x < 8; ++x)
    for (int y = 0; y < 8; ++y)
      for (int z = 0; z < 8; ++z) edt.set(VoxelIndex(x, y, z), x == 7 ? Occupancy::Occupied : Occupancy::Free);
  edt.update();
  edt.set(VoxelIndex(10, 3, 3), Occupancy::Free);  // the neighbouring chunk, first seen now
  edt.update();
  CHECK(*edt.field()->distance(VoxelIndex(10, 3, 3)) == Approx(0.3));
  CHECK_THROWS_WITH(IncrementalEdt(0.001, 100.0, true), Catch::Contains("exceeds 1000"));
  CHECK_NOTHROW(IncrementalEdt(0.01, 10.0, true));
}

TEST_CASE("incremental EDT: the occupied sphere makes unknown voxels obstacles until observed", "[maps_octomap]") {
  IncrementalEdt edt(kRes, kMax, false);
  // A known free slab z = 0..7 of x, y = 0..15; everything else unknown (and, without the
  // sphere, no obstacle).
  for (int z = 0; z < 8; ++z)
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 16; ++x) edt.set(VoxelIndex(x, y, z), Occupancy::Free);
  edt.update();
  CHECK(*edt.field()->distance(VoxelIndex(8, 8, 7)) == Approx(kMax));  // nothing within the clamp
  // Sphere of 0.55 m around the centre of voxel (8, 8, 7): the unknown voxels above the slab.
  const Eigen::Vector3d c = (Eigen::Vector3d(8, 8, 7) + Eigen::Vector3d::Constant(0.5)) * kRes;
  const std::size_t marked = edt.hallucinate(c, 0.55);
  edt.update();
  CHECK(marked > 100);
  CHECK(edt.hallucinate(c, 0.55) == 0);  // sticky: nothing left to mark
  const auto f = edt.field();
  CHECK(f->hallucinated(VoxelIndex(8, 8, 8)));
  CHECK_FALSE(f->hallucinated(VoxelIndex(8, 8, 7)));  // known voxels are left alone
  CHECK(f->occupancy(VoxelIndex(8, 8, 8)) == Occupancy::Unknown);
  CHECK(*f->distance(VoxelIndex(8, 8, 7)) == Approx(kRes));     // the obstacle right above
  CHECK(*f->distance(VoxelIndex(8, 8, 3)) == Approx(5 * kRes));  // straight up to z = 8
  // Observed free: the voxel stops being an obstacle, its neighbours' distances follow.
  for (int x = 0; x < 16; ++x)
    for (int y = 0; y < 16; ++y) edt.set(VoxelIndex(x, y, 8), Occupancy::Free);
  edt.update();
  CHECK_FALSE(edt.field()->hallucinated(VoxelIndex(8, 8, 8)));
  CHECK(*edt.field()->distance(VoxelIndex(8, 8, 7)) == Approx(2 * kRes));
}

TEST_CASE("distance field: chunk lookups answer the same through the dense index and the hash", "[maps_octomap]") {
  DistanceField f;
  f.resolution = 0.1;
  f.max_distance = 2.0;
  auto chunk = [](std::int32_t sq) {
    auto c = std::make_shared<DistanceChunk>();
    c->sqdist.fill(sq);
    c->flags.fill(static_cast<std::uint8_t>(Occupancy::Free));
    return c;
  };
  f.chunks[Eigen::Vector3i(0, 0, 0)] = chunk(4);
  f.chunks[Eigen::Vector3i(-2, 1, 3)] = chunk(9);
  DistanceField far = f;
  far.chunks[Eigen::Vector3i(4000, -4000, 4000)] = chunk(16);  // 8000^3 chunks: too many to index
  auto answers = [](const DistanceField& g) {
    std::vector<std::optional<double>> a;
    for (const VoxelIndex& v : {VoxelIndex(3, 4, 5), VoxelIndex(-16, 8, 24), VoxelIndex(-9, 15, 31), VoxelIndex(8, 0, 0),
                                VoxelIndex(-17, 0, 0), VoxelIndex(32000, -32000, 32000), VoxelIndex(-32768, 0, 0)})
      a.push_back(g.distance(v));
    return a;
  };
  const auto hashed = answers(f);
  CHECK(hashed[0] == Approx(0.2));
  CHECK(hashed[1] == Approx(0.3));
  CHECK(hashed[2] == Approx(0.3));
  CHECK(!hashed[3]);
  CHECK(!hashed[4]);
  f.index_chunks();
  CHECK(answers(f) == hashed);
  far.index_chunks();
  const auto far_answers = answers(far);
  CHECK(far_answers[5] == Approx(0.4));
  CHECK(std::vector<std::optional<double>>(far_answers.begin(), far_answers.begin() + 5) ==
        std::vector<std::optional<double>>(hashed.begin(), hashed.begin() + 5));
  CHECK(f.occupancy(VoxelIndex(3, 4, 5)) == Occupancy::Free);
  CHECK(f.occupancy(VoxelIndex(100, 4, 5)) == Occupancy::Unknown);
}
