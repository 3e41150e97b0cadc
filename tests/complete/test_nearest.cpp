// complete.nearest: exact nearest-valid-pixel fill (checked against brute force).
#include <catch2/catch.hpp>
#include <cmath>

#include "augplan/rng.hpp"
#include "augplan/complete/nearest_fill.hpp"

using namespace augplan;
using namespace augplan::complete;

TEST_CASE("nearest: the distance equals the brute-force nearest valid pixel", "[complete][nearest]") {
  for (double density : {0.002, 0.02, 0.3}) {
    Rng rng(static_cast<std::uint64_t>(density * 1000));
    Image<float> sparse(64, 48);
    std::vector<std::pair<int, int>> pts;
    for (int y = 0; y < 48; ++y)
      for (int x = 0; x < 64; ++x)
        if (rng.bernoulli(density)) {
          sparse.at(x, y) = 1.0f + static_cast<float>(pts.size());
          pts.emplace_back(x, y);
        }
    if (pts.empty()) {
      sparse.at(5, 5) = 1.0f;
      pts.emplace_back(5, 5);
    }
    const NearestFillResult r = nearest_fill(sparse, true);
    CHECK(r.valid == pts.size());
    int wrong = 0;
    for (int y = 0; y < 48; ++y)
      for (int x = 0; x < 64; ++x) {
        double best = 1e30;
        for (auto [px, py] : pts) best = std::min(best, std::hypot(double(x - px), double(y - py)));
        wrong += std::abs(r.distance.at(x, y) - best) > 1e-4;
        // the value comes from a valid pixel at exactly that distance
        const int k = static_cast<int>(r.depth.at(x, y)) - 1;
        REQUIRE((k >= 0 && k < static_cast<int>(pts.size())));
        wrong += std::abs(std::hypot(double(x - pts[k].first), double(y - pts[k].second)) - best) > 1e-4;
        if (sparse.at(x, y) > 0) wrong += r.depth.at(x, y) != sparse.at(x, y);
      }
    CHECK(wrong == 0);
  }
}

TEST_CASE("nearest: all-invalid input gives all-invalid output, one pixel fills everything", "[complete][nearest]") {
  Image<float> sparse(20, 10);
  NearestFillResult r = nearest_fill(sparse);
  CHECK(r.valid == 0);
  for (float z : r.depth.storage()) CHECK(z == 0.0f);
  sparse.at(19, 9) = 2.5f;
  sparse.at(3, 3) = std::numeric_limits<float>::quiet_NaN();  // not valid
  r = nearest_fill(sparse);
  CHECK(r.valid == 1);
  for (float z : r.depth.storage()) CHECK(z == 2.5f);
}

TEST_CASE("nearest: ties between equally near samples are broken as they always were", "[complete][nearest]") {
  // A lattice (every pixel between two lattice points is a tie) plus random samples. The hash
  // of the fill was taken with the first implementation (boundaries of the lower envelope as
  // double quotients); the exact-fraction envelope must reproduce it, as must
  // tools/train/downscale.py's replica of it.
  Image<float> sparse(97, 61);
  Rng rng(7);
  for (int y = 0; y < 61; ++y)
    for (int x = 0; x < 97; ++x)
      if ((x % 6 == 0 && y % 4 == 0) || rng.bernoulli(0.01)) sparse.at(x, y) = static_cast<float>(1 + x + 100 * y);
  const NearestFillResult r = nearest_fill(sparse);
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the filled values
  for (float z : r.depth.storage()) {
    h ^= static_cast<std::uint64_t>(z);
    h *= 1099511628211ull;
  }
  CHECK(h == 18170942085947774702ull);
}
