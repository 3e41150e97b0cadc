// Procedural albedo patterns. Every pattern is a pure function of (appearance, s, t), built
// from integer hashing, so rendering is deterministic and thread-safe.
#include <algorithm>
#include <cmath>

#include "augplan/sim/appearance.hpp"

namespace augplan::sim {
namespace {

std::uint32_t hash3(std::int64_t x, std::int64_t y, std::uint32_t seed) {
  // A small integer mixer (lowbias32-style); quality is ample for textures.
  std::uint32_t h = static_cast<std::uint32_t>(x) * 0x8da6b343u ^
                    static_cast<std::uint32_t>(y) * 0xd8163841u ^ seed * 0xcb1ab31fu;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return h;
}
double hash01(std::int64_t x, std::int64_t y, std::uint32_t seed) {
  return (hash3(x, y, seed) >> 8) * (1.0 / 16777216.0);
}

/// std::floor for texture coordinates: truncation and a correction (baseline x86-64 has no
/// floor instruction; the patterns take one to eight per pixel). Equal to std::floor for every
/// finite x (beyond 2^52 every double is an integer), the sign of a zero aside.
double floor_of(double x) {
  if (!(std::abs(x) < 0x1p52)) return std::floor(x);
  const double t = static_cast<double>(static_cast<std::int64_t>(x));
  return t > x ? t - 1.0 : t;
}

double smooth(double x) { return x * x * (3.0 - 2.0 * x); }

/// Bilinear value noise in [0, 1) with smoothstep weights.
double value_noise(double x, double y, std::uint32_t seed) {
  const double fx = floor_of(x), fy = floor_of(y);
  const auto ix = static_cast<std::int64_t>(fx), iy = static_cast<std::int64_t>(fy);
  const double ax = smooth(x - fx), ay = smooth(y - fy);
  const double a = hash01(ix, iy, seed), b = hash01(ix + 1, iy, seed);
  const double c = hash01(ix, iy + 1, seed), d = hash01(ix + 1, iy + 1, seed);
  return (a + (b - a) * ax) * (1 - ay) + (c + (d - c) * ax) * ay;
}

double fbm(double x, double y, std::uint32_t seed, int octaves) {
  double sum = 0, amp = 0.5, norm = 0;
  for (int o = 0; o < octaves; ++o) {
    sum += amp * value_noise(x, y, seed + 17u * o);
    norm += amp;
    x *= 2.03;
    y *= 2.03;
    amp *= 0.5;
  }
  return sum / norm;
}

Bgr scaled(const Bgr& c, double f) {
  Bgr out;
  for (int i = 0; i < 3; ++i)
    out[i] = static_cast<std::uint8_t>(std::clamp(c[i] * f + 0.5, 0.0, 255.0));
  return out;
}

Bgr mix(const Bgr& a, const Bgr& b, double w) {
  Bgr out;
  for (int i = 0; i < 3; ++i)
    out[i] = static_cast<std::uint8_t>(std::lround(a[i] + (b[i] - a[i]) * std::clamp(w, 0.0, 1.0)));
  return out;
}

// A fixed poster palette (B, G, R) mixed with the appearance colour.
constexpr Bgr kPalette[] = {{40, 40, 200},  {200, 120, 30}, {40, 190, 230}, {60, 160, 60},
                            {235, 235, 235}, {30, 30, 30},   {150, 60, 150}, {90, 140, 220}};

Bgr wood(const Appearance& a, double s, double t) {
  const double plank = 0.12 * a.scale;
  const double u = s / plank;
  const double pi = floor_of(u);
  const double fu = u - pi;
  // Planks are staggered along their length; seams are dark 6 mm gaps.
  const double len = 1.2 * a.scale;
  const double tv = t / len + hash01(static_cast<std::int64_t>(pi), 7, a.seed);
  const double fv = tv - floor_of(tv);
  const double seam_u = 0.006 / plank, seam_v = 0.006 / len;
  if (fu < seam_u || fv < seam_v) return scaled(a.color, 0.35);
  const std::int64_t cell = static_cast<std::int64_t>(floor_of(tv));
  const double shade = 0.8 + 0.35 * hash01(static_cast<std::int64_t>(pi), cell, a.seed);
  const double warp = 4.0 * fbm(s * 6.0 / a.scale, t * 0.8 / a.scale, a.seed, 3);
  const double grain = 0.5 + 0.5 * std::sin((fu * 28.0 + warp) * 3.14159265);
  return scaled(a.color, shade * (0.78 + 0.3 * grain * grain));
}

Bgr fabric(const Appearance& a, double s, double t) {
  const double thread = 0.004 * a.scale;
  const auto is = static_cast<std::int64_t>(floor_of(s / thread));
  const auto it = static_cast<std::int64_t>(floor_of(t / thread));
  const double weave = ((is + it) & 1) ? 0.9 : 1.08;
  // Coloured bands (a tartan-like stripe pattern) give decimetre-scale edges.
  const double band = 0.05 * a.scale;
  const auto bs = static_cast<std::int64_t>(floor_of(s / band));
  const auto bt = static_cast<std::int64_t>(floor_of(t / band));
  const double stripe = (bs % 3 == 0 ? 0.65 : 1.0) * (bt % 4 == 0 ? 0.7 : 1.0);
  const double fuzz = 0.9 + 0.2 * value_noise(s / thread * 0.5, t / thread * 0.5, a.seed);
  return scaled(a.color, weave * stripe * fuzz);
}

Bgr poster(const Appearance& a, double s, double t) {
  // Two nested irregular grids: column widths and row heights drawn from hashes.
  const double cell = 0.25 * a.scale;
  const auto cs = static_cast<std::int64_t>(floor_of(s / cell));
  const auto ct = static_cast<std::int64_t>(floor_of(t / cell));
  const double fs = s / cell - cs, ft = t / cell - ct;
  const double split_s = 0.25 + 0.5 * hash01(cs, ct, a.seed + 1);
  const double split_t = 0.25 + 0.5 * hash01(cs, ct, a.seed + 2);
  const int quad = (fs > split_s ? 1 : 0) + (ft > split_t ? 2 : 0);
  const double border = 0.012 / cell;
  if (fs < border || ft < border || std::abs(fs - split_s) < border * 0.6 ||
      std::abs(ft - split_t) < border * 0.6)
    return {20, 20, 20};
  const Bgr& p = kPalette[hash3(cs * 4 + quad, ct, a.seed) % 8];
  return mix(p, a.color, 0.25);
}

Bgr tiles(const Appearance& a, double s, double t) {
  const double tile = 0.3 * a.scale;
  const auto is = static_cast<std::int64_t>(floor_of(s / tile));
  const auto it = static_cast<std::int64_t>(floor_of(t / tile));
  const double fs = s / tile - is, ft = t / tile - it;
  const double grout = 0.008 / tile;
  if (fs < grout || ft < grout) return scaled(a.color, 0.55);
  const double shade = 0.82 + 0.3 * hash01(is, it, a.seed);
  const double speck = 0.94 + 0.12 * value_noise(s * 60.0 / a.scale, t * 60.0 / a.scale, a.seed);
  return scaled(a.color, shade * speck);
}

Bgr noise(const Appearance& a, double s, double t) {
  const double f = 1.0 / (0.15 * a.scale);
  const double n = fbm(s * f, t * f, a.seed, 4);
  // Quantised to four levels: sharp iso-contours are the edges.
  const double level = floor_of(n * 4.0 * 1.2 - 0.4);
  return scaled(a.color, 0.45 + 0.28 * std::clamp(level, 0.0, 3.0));
}

Bgr checker(const Appearance& a, double s, double t) {
  const auto is = static_cast<std::int64_t>(floor_of(s / a.scale));
  const auto it = static_cast<std::int64_t>(floor_of(t / a.scale));
  return ((is + it) & 1) ? Bgr{20, 20, 20} : a.color;
}

}  // namespace

const char* to_string(Pattern p) {
  switch (p) {
    case Pattern::Paint: return "paint";
    case Pattern::Wood: return "wood";
    case Pattern::Fabric: return "fabric";
    case Pattern::Poster: return "poster";
    case Pattern::Tiles: return "tiles";
    case Pattern::Noise: return "noise";
    case Pattern::Checker: return "checker";
  }
  return "?";
}

std::optional<Pattern> pattern_from_string(std::string_view name) {
  for (Pattern p : {Pattern::Paint, Pattern::Wood, Pattern::Fabric, Pattern::Poster,
                    Pattern::Tiles, Pattern::Noise, Pattern::Checker})
    if (name == to_string(p)) return p;
  return std::nullopt;
}

Material default_material(Pattern p) {
  return p == Pattern::Paint ? Material::Textureless : Material::Textured;
}

Bgr evaluate(const Appearance& a, double s, double t) {
  switch (a.pattern) {
    case Pattern::Paint: return a.color;
    case Pattern::Wood: return wood(a, s, t);
    case Pattern::Fabric: return fabric(a, s, t);
    case Pattern::Poster: return poster(a, s, t);
    case Pattern::Tiles: return tiles(a, s, t);
    case Pattern::Noise: return noise(a, s, t);
    case Pattern::Checker: return checker(a, s, t);
  }
  return a.color;
}

}  // namespace augplan::sim
