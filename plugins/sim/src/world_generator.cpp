// Procedural indoor layouts; see world_generator.hpp and docs/worlds.md ("Generated worlds").
//
// Each family first partitions the footprint into axis-aligned rooms and chooses which
// neighbours are joined (doors, wide openings); walls then follow from the rooms' shared edges,
// furniture is placed against walls away from the openings, and everything is written as layout
// YAML. Every random choice comes from augplan::Rng streams derived from the seed and a name
// (one per room for the furniture), so the text is the same on every machine.
#include "augplan/sim/world_generator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>

#include "augplan/rng.hpp"
#include "augplan/sim/layout.hpp"

namespace augplan::sim {
namespace {

using Box = Eigen::AlignedBox2d;
using Eigen::Vector2d;
constexpr double kEps = 1e-6;

std::string f3(double v) {
  const std::string s = fmt::format("{:.3f}", v);
  return s == "-0.000" ? "0.000" : s;
}
std::string xy(double x, double y) { return "[" + f3(x) + ", " + f3(y) + "]"; }
std::string xyz(double x, double y, double z) { return "[" + f3(x) + ", " + f3(y) + ", " + f3(z) + "]"; }

struct FamilyLimits {
  double w_lo, w_hi, d_lo, d_hi;      // drawn sizes
  double w_min, w_max, d_min, d_max;  // accepted explicit sizes
  double h_lo, h_hi, h_min, h_max;
};
FamilyLimits limits_of(WorldFamily f) {
  switch (f) {
    case WorldFamily::Apartment: return {12, 18, 8, 12, 9, 30, 7, 20, 2.5, 3.0, 2.3, 4.0};
    case WorldFamily::Office: return {20, 30, 10, 19, 14, 60, 9, 24, 2.6, 3.2, 2.3, 4.0};
    case WorldFamily::House: return {10, 16, 8, 13, 8, 25, 7, 20, 2.4, 3.4, 2.3, 4.0};
    case WorldFamily::Hall: return {24, 36, 16, 24, 15, 60, 10, 40, 6.0, 9.0, 4.5, 15.0};
  }
  return {};
}

/// A requested connection between two rooms.
struct Link {
  int a, b;
  bool wide;
};

/// The wall edge two rooms share: the segment from `p0` to `p1` (axis-aligned).
struct SharedEdge {
  Vector2d p0, p1;
  double length() const { return (p1 - p0).norm(); }
};
std::optional<SharedEdge> shared_edge(const Box& a, const Box& b) {
  for (int axis = 0; axis < 2; ++axis) {
    const int other = 1 - axis;
    double at;
    if (std::abs(a.max()[axis] - b.min()[axis]) < kEps) at = a.max()[axis];
    else if (std::abs(b.max()[axis] - a.min()[axis]) < kEps) at = b.max()[axis];
    else continue;
    const double lo = std::max(a.min()[other], b.min()[other]), hi = std::min(a.max()[other], b.max()[other]);
    if (hi - lo < 0.05) continue;
    Vector2d p0, p1;
    p0[axis] = p1[axis] = at;
    p0[other] = lo;
    p1[other] = hi;
    return SharedEdge{p0, p1};
  }
  return std::nullopt;
}

bool overlaps(const Box& a, const Box& b, double gap = 0.0) {
  return a.min().x() < b.max().x() + gap && b.min().x() < a.max().x() + gap && a.min().y() < b.max().y() + gap &&
         b.min().y() < a.max().y() + gap;
}

/// Builds one world: rooms and links from a family, then walls, furniture and the YAML text.
class Generator {
 public:
  explicit Generator(const GeneratorOptions& o) : o_(o), rng_(derive_seed(o.seed, std::string("generator/") + to_string(o.family))) {
    const FamilyLimits L = limits_of(o.family);
    W_ = o.width > 0 ? o.width : round_to(rng_.uniform(L.w_lo, L.w_hi), 0.1);
    D_ = o.depth > 0 ? o.depth : round_to(rng_.uniform(L.d_lo, L.d_hi), 0.1);
    H_ = o.height > 0 ? o.height : round_to(rng_.uniform(L.h_lo, L.h_hi), 0.05);
    wall_t_ = o.family == WorldFamily::Hall ? 0.2 : round_to(rng_.uniform(0.1, 0.15), 0.01);
    door_top_ = std::min(2.1, H_ - 0.2);
  }

  GeneratedWorld run() {
    switch (o_.family) {
      case WorldFamily::Apartment: apartment(); break;
      case WorldFamily::Office: office(); break;
      case WorldFamily::House: house(); break;
      case WorldFamily::Hall: hall(); break;
    }
    GeneratedWorld g;
    g.name = std::string(to_string(o_.family)) + "_" + std::to_string(o_.seed);
    g.footprint = Box(Vector2d(0, 0), Vector2d(W_, D_));
    g.height = H_;
    emit_walls(g);
    for (std::size_t i = 0; i < rooms_.size(); ++i) furnish(static_cast<int>(i));
    for (const auto& r : rooms_) g.rooms.push_back({r.kind, r.box});
    g.layout = text(g.name);
    return g;
  }

 private:
  struct Room {
    std::string kind;
    Box box;
    std::vector<Box> keep_free;  // door approaches and placed furniture (xy)
    std::vector<Box> placed;
  };

  static double round_to(double v, double step) { return std::round(v / step) * step; }
  double door_width() { return round_to(rng_.uniform(o_.door_min, o_.door_max), 0.05); }

  int add_room(std::string kind, double x0, double y0, double x1, double y1) {
    rooms_.push_back({std::move(kind), Box(Vector2d(x0, y0), Vector2d(x1, y1)), {}, {}});
    return static_cast<int>(rooms_.size()) - 1;
  }
  /// Splits [lo, hi] into pieces of width in [w_lo, w_hi]; a short remainder joins the last.
  std::vector<double> split(double lo, double hi, double w_lo, double w_hi) {
    std::vector<double> cuts{lo};
    double x = lo;
    while (hi - x > w_hi) {
      double w = round_to(rng_.uniform(w_lo, w_hi), 0.1);
      if (hi - (x + w) < w_lo) w = (hi - x) / 2;
      x += w;
      cuts.push_back(x);
    }
    cuts.push_back(hi);
    return cuts;
  }
  const char* pick(std::initializer_list<const char*> names) {
    const auto i = rng_.below(names.size());
    return *(names.begin() + i);
  }

  // ---- families ---------------------------------------------------------------------------
  void apartment() {
    const double wc = round_to(rng_.uniform(1.2, 1.6), 0.05);
    const double lw = round_to(rng_.uniform(4.0, 6.0), 0.1);
    const double ds = round_to(rng_.uniform(3.3, D_ - wc - 3.3), 0.1);
    const double x_end = W_ - lw;
    const int corridor = add_room("corridor", 0, ds, x_end, ds + wc);
    const int living = add_room("living", x_end, 0, W_, D_);
    links_.push_back({corridor, living, true});
    for (int side = 0; side < 2; ++side) {
      const double y0 = side == 0 ? 0 : ds + wc, y1 = side == 0 ? ds : D_;
      const auto cuts = split(0, x_end, 2.6, 4.6);
      int prev = -1;
      for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
        const double w = cuts[k + 1] - cuts[k];
        const char* kind = w < 3.0 ? pick({"bathroom", "storage", "study"}) : pick({"bedroom", "bedroom", "kitchen", "study"});
        const int r = add_room(kind, cuts[k], y0, cuts[k + 1], y1);
        links_.push_back({r, corridor, false});
        if (prev >= 0 && rng_.bernoulli(0.25)) links_.push_back({prev, r, false});
        prev = r;
      }
      if (prev >= 0 && rng_.bernoulli(0.4)) links_.push_back({prev, living, false});
    }
    mirror_randomly();
  }

  void office() {
    const bool two = D_ >= 15.5;
    const double wc = round_to(rng_.uniform(1.6, 2.2), 0.05);
    auto row_of_offices = [&](double y0, double y1, std::vector<int> corridors, double x0, double x1,
                              double w_lo, double w_hi, std::initializer_list<const char*> kinds) {
      const auto cuts = split(x0, x1, w_lo, w_hi);
      int prev = -1;
      for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
        const int r = add_room(pick(kinds), cuts[k], y0, cuts[k + 1], y1);
        const int c = corridors[rng_.below(corridors.size())];
        links_.push_back({r, c, false});
        if (prev >= 0 && rng_.bernoulli(0.2)) links_.push_back({prev, r, false});
        prev = r;
      }
    };
    if (!two) {
      const double ds = round_to((D_ - wc) / 2 + rng_.uniform(-0.8, 0.8), 0.1);
      const int c = add_room("corridor", 0, ds, W_, ds + wc);
      row_of_offices(0, ds, {c}, 0, W_, 2.6, 4.0, {"office", "office", "meeting", "storage"});
      row_of_offices(ds + wc, D_, {c}, 0, W_, 2.6, 4.0, {"office", "office", "meeting", "kitchen"});
      return mirror_randomly();
    }
    // Two corridors around a middle row, joined at both ends: a loop.
    const double ds = round_to(rng_.uniform(3.4, 4.4), 0.1), dn = round_to(rng_.uniform(3.4, 4.4), 0.1);
    const double y_c1 = ds, y_c2 = D_ - dn - wc;
    const double wl = round_to(rng_.uniform(1.6, 2.2), 0.05);
    const int c1 = add_room("corridor", 0, y_c1, W_, y_c1 + wc);
    const int c2 = add_room("corridor", 0, y_c2, W_, y_c2 + wc);
    const int l1 = add_room("corridor", 0, y_c1 + wc, wl, y_c2);
    const int l2 = add_room("corridor", W_ - wl, y_c1 + wc, W_, y_c2);
    for (int l : {l1, l2}) {
      links_.push_back({l, c1, true});
      links_.push_back({l, c2, true});
    }
    row_of_offices(0, ds, {c1}, 0, W_, 2.6, 4.0, {"office", "office", "meeting", "storage"});
    row_of_offices(D_ - dn, D_, {c2}, 0, W_, 2.6, 4.0, {"office", "office", "meeting", "kitchen"});
    row_of_offices(y_c1 + wc, y_c2, {c1, c2}, wl, W_ - wl, 3.0, 6.0, {"meeting", "kitchen", "storage", "office"});
    mirror_randomly();
  }

  void house() {
    std::vector<Box> leaves;
    const double target = rng_.uniform(11.0, 20.0);
    std::function<void(Box, int)> bsp = [&](Box b, int depth) {
      const Vector2d s = b.sizes();
      const int axis = s.x() >= s.y() ? 0 : 1;
      const bool must = s[axis] > 6.5;
      if (s[axis] < 5.4 || (!must && (s.prod() < target || depth > 5))) {
        leaves.push_back(b);
        return;
      }
      const double cut = round_to(b.min()[axis] + s[axis] * rng_.uniform(0.35, 0.65), 0.1);
      Box lo = b, hi = b;
      lo.max()[axis] = cut;
      hi.min()[axis] = cut;
      bsp(lo, depth + 1);
      bsp(hi, depth + 1);
    };
    bsp(Box(Vector2d(0, 0), Vector2d(W_, D_)), 0);
    // An irregular outline: a corner room becomes solid when the rest stays connected.
    std::vector<char> removed(leaves.size(), 0);
    if (leaves.size() >= 5 && rng_.bernoulli(0.6)) {
      std::vector<int> corners;
      for (std::size_t i = 0; i < leaves.size(); ++i) {
        const Box& b = leaves[i];
        const bool xs = b.min().x() < kEps || b.max().x() > W_ - kEps, ys = b.min().y() < kEps || b.max().y() > D_ - kEps;
        if (xs && ys && b.sizes().prod() < 0.3 * W_ * D_) corners.push_back(static_cast<int>(i));
      }
      if (!corners.empty()) {
        const int c = corners[rng_.below(corners.size())];
        removed[c] = 1;
        if (!connected(leaves, removed)) removed[c] = 0;
        else solids_.push_back(leaves[c]);
      }
    }
    std::vector<int> id(leaves.size(), -1);
    for (std::size_t i = 0; i < leaves.size(); ++i) {
      if (removed[i]) continue;
      const Vector2d s = leaves[i].sizes();
      const char* kind = std::min(s.x(), s.y()) < 2.4 ? "hallway"
                         : s.prod() < 9.0          ? pick({"bathroom", "storage", "study"})
                                                   : pick({"living", "bedroom", "kitchen", "bedroom", "study"});
      id[i] = add_room(kind, leaves[i].min().x(), leaves[i].min().y(), leaves[i].max().x(), leaves[i].max().y());
    }
    // A random spanning tree over rooms that share enough wall, plus a few loops.
    const int n = static_cast<int>(rooms_.size());
    std::vector<std::pair<int, int>> edges;
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b)
        if (auto e = shared_edge(rooms_[a].box, rooms_[b].box); e && e->length() >= min_door_edge())
          edges.emplace_back(a, b);
    std::vector<char> in(n, 0);
    in[rng_.below(n)] = 1;
    for (int added = 1; added < n;) {
      std::vector<std::size_t> frontier;
      for (std::size_t k = 0; k < edges.size(); ++k)
        if (in[edges[k].first] != in[edges[k].second]) frontier.push_back(k);
      if (frontier.empty()) break;  // cannot happen: connected() was checked
      const auto [a, b] = edges[frontier[rng_.below(frontier.size())]];
      in[a] = in[b] = 1;
      ++added;
      links_.push_back({a, b, wide_ok(a, b) && rng_.bernoulli(0.4)});
    }
    for (const auto& edge : edges) {
      // Plain names, not a structured binding: clang before 16 cannot capture bindings.
      const auto a = edge.first, b = edge.second;
      const bool linked = std::any_of(links_.begin(), links_.end(), [&](const Link& l) {
        return (l.a == a && l.b == b) || (l.a == b && l.b == a);
      });
      if (!linked && rng_.bernoulli(0.25)) links_.push_back({a, b, wide_ok(a, b) && rng_.bernoulli(0.5)});
    }
  }
  /// The shortest shared wall that still takes a door of door_min with the corner margins.
  double min_door_edge() const { return o_.door_min + 2 * (wall_t_ / 2 + 0.2) + 0.05; }
  bool wide_ok(int a, int b) const {
    const auto e = shared_edge(rooms_[a].box, rooms_[b].box);
    return e && e->length() >= 2.4;
  }
  bool connected(const std::vector<Box>& leaves, const std::vector<char>& removed) const {
    const int n = static_cast<int>(leaves.size());
    std::vector<char> seen(n, 0);
    std::vector<int> stack;
    for (int i = 0; i < n; ++i)
      if (!removed[i]) {
        stack.push_back(i);
        seen[i] = 1;
        break;
      }
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      for (int j = 0; j < n; ++j) {
        if (seen[j] || removed[j]) continue;
        const auto e = shared_edge(leaves[i], leaves[j]);
        if (e && e->length() >= min_door_edge()) seen[j] = 1, stack.push_back(j);
      }
    }
    for (int i = 0; i < n; ++i)
      if (!removed[i] && !seen[i]) return false;
    return true;
  }

  void hall() {
    const int hall_room = add_room("hall", 0, 0, W_, D_);
    // A mezzanine along the north wall, flown under at 1-2.5 m.
    const double md = round_to(rng_.uniform(3.5, 5.0), 0.1);
    const double mx0 = round_to(rng_.uniform(0.0, W_ * 0.4), 0.1), mx1 = round_to(std::min(W_, mx0 + rng_.uniform(8.0, 14.0)), 0.1);
    const double mz = round_to(rng_.uniform(2.9, 3.4), 0.05);
    hall_items_.push_back("{type: box, label: mezzanine, center: " + xyz((mx0 + mx1) / 2, D_ - md / 2, mz + 0.1) +
                          ", size: " + xyz(mx1 - mx0, md, 0.2) + ", appearance: {pattern: noise, color: [120, 120, 125]}}");
    for (double x = mx0 + 0.3; x <= mx1 - 0.2; x += 4.0)
      hall_items_.push_back("{type: cylinder, label: post, base: " + xy(x, D_ - md + 0.15) + ", height: " + f3(mz) +
                            ", radius: 0.1, appearance: {pattern: paint, color: [200, 150, 40]}}");
    hall_items_.push_back("{type: railing, from: " + xyz(mx0, D_ - md + 0.05, mz + 0.2) + ", to: " +
                          xyz(mx1, D_ - md + 0.05, mz + 0.2) + ", height: 1.0}");
    const double lx = round_to(rng_.uniform(mx0 + 1.0, mx1 - 1.0), 0.1);
    hall_items_.push_back("{type: ladder, position: " + xy(lx, D_ - md - 0.6) + ", yaw: 90, height: " + f3(mz + 1.0) +
                          ", lean: -12}");
    Room& hr = rooms_[hall_room];
    hr.placed.push_back(Box(Vector2d(lx - 0.5, D_ - md - 1.6), Vector2d(lx + 0.5, D_ - md)));
    // Rack rows between y = 2 and the mezzanine, with aisles and cross aisles.
    const double aisle = round_to(rng_.uniform(2.6, 3.4), 0.1);
    const double rack_d = round_to(rng_.uniform(0.9, 1.2), 0.05);
    const double rack_h = round_to(std::min(H_ - 1.0, rng_.uniform(2.5, 4.5)), 0.1);
    const double x_lo = round_to(rng_.uniform(3.0, 5.0), 0.1), x_hi = W_ - round_to(rng_.uniform(3.0, 5.0), 0.1);
    for (double y = round_to(rng_.uniform(2.5, 4.0), 0.1); y + rack_d < D_ - md - aisle; y += rack_d + aisle) {
      for (double x = x_lo; x < x_hi - 2.0;) {
        const double len = std::min(x_hi - x, round_to(rng_.uniform(4.0, 9.0), 0.1));
        const Box fp(Vector2d(x, y), Vector2d(x + len, y + rack_d));
        hr.placed.push_back(fp);
        hall_items_.push_back("{type: shelf, label: rack, position: " + xy(x + len / 2, y + rack_d / 2) +
                              ", yaw: 0, size: " + xyz(len, rack_d, rack_h) + ", shelves: " +
                              std::to_string(3 + rng_.below(3)) + ", fill: " + f3(rng_.uniform(0.5, 0.9)) +
                              ", appearance: {pattern: paint, color: [40, 80, 170]}}");
        x += len + round_to(rng_.uniform(2.5, 3.5), 0.1);
      }
    }
    // Columns on a grid, skipped where they would stand in a rack.
    const double sx = round_to(rng_.uniform(6.0, 8.0), 0.5), sy = round_to(rng_.uniform(6.0, 8.0), 0.5);
    for (double x = sx; x < W_ - 1.0; x += sx)
      for (double y = sy; y < D_ - 1.0; y += sy) {
        const Box fp(Vector2d(x - 0.2, y - 0.2), Vector2d(x + 0.2, y + 0.2));
        if (std::any_of(hr.placed.begin(), hr.placed.end(), [&](const Box& b) { return overlaps(b, fp, 1.2); })) continue;
        hr.placed.push_back(fp);
        hall_items_.push_back("{type: box, label: column, center: " + xyz(x, y, H_ / 2) + ", size: " + xyz(0.4, 0.4, H_) +
                              ", appearance: [concrete, {pattern: paint, color: [180, 180, 175]}]}");
      }
    // Pipes under the ceiling.
    for (int k = 0, n = 2 + static_cast<int>(rng_.below(3)); k < n; ++k) {
      const double y = rng_.uniform(1.0, D_ - 1.0), z = H_ - rng_.uniform(0.4, 1.0);
      hall_items_.push_back("{type: cylinder, label: pipe, from: " + xyz(0.3, y, z) + ", to: " + xyz(W_ - 0.3, y, z) +
                            ", radius: " + f3(rng_.uniform(0.04, 0.12)) + ", appearance: {pattern: paint, color: [150, 150, 150]}}");
    }
    // A site office in a corner: two walls and a door.
    if (rng_.bernoulli(0.6)) {
      const double ow = round_to(rng_.uniform(3.5, 5.0), 0.1), od = round_to(rng_.uniform(3.0, 4.0), 0.1);
      const Box ob(Vector2d(W_ - ow, 0), Vector2d(W_, od));
      if (std::none_of(hr.placed.begin(), hr.placed.end(), [&](const Box& b) { return overlaps(b, ob, 1.5); })) {
        rooms_[hall_room].keep_free.push_back(Box(ob.min().array() - 0.8, ob.max().array() + 0.8));
        const int off = add_room("office", W_ - ow, 0, W_, od);
        split_hall_ = off;
        links_.push_back({off, hall_room, false});
      }
    }
  }

  void mirror_randomly() {
    const bool mx = rng_.bernoulli(0.5), my = rng_.bernoulli(0.5);
    for (auto& r : rooms_) {
      Box b = r.box;
      if (mx) b = Box(Vector2d(W_ - r.box.max().x(), b.min().y()), Vector2d(W_ - r.box.min().x(), b.max().y()));
      Box c = b;
      if (my) c = Box(Vector2d(b.min().x(), D_ - b.max().y()), Vector2d(b.max().x(), D_ - b.min().y()));
      r.box = c;
    }
  }

  // ---- walls and openings -------------------------------------------------------------------
  std::string wall_appearance(Rng& rng) const {
    if (rng.bernoulli(o_.textureless_rate)) return "[plaster, plaster_warm, plaster_blue]";
    return "[wallpaper, tiles_white, panel_wood, concrete]";
  }

  void emit_walls(GeneratedWorld& g) {
    Rng rng(derive_seed(o_.seed, "walls"));
    const int n = static_cast<int>(rooms_.size());
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b) {
        const std::optional<SharedEdge> e = shared_edge(rooms_[a].box, rooms_[b].box);
        if (!e) continue;
        const auto link = std::find_if(links_.begin(), links_.end(), [&](const Link& l) {
          return (l.a == a && l.b == b) || (l.a == b && l.b == a);
        });
        std::string openings;
        if (link != links_.end()) {
          // A wide link along a whole side of the smaller room has no wall at all (a corridor
          // that opens into a living room, the ends of an office loop).
          if (link->wide && full_side(*e, a, b)) {
            open_edge(*e, *link, g);
            continue;
          }
          openings = opening_on(*e, *link, rng, g);
        }
        walls_.push_back("{from: " + xy(e->p0.x(), e->p0.y()) + ", to: " + xy(e->p1.x(), e->p1.y()) +
                         ", thickness: " + f3(wall_t_) + ", appearance: " + wall_appearance(rng) +
                         (openings.empty() ? "" : ", openings: [" + openings + "]") + "}");
      }
    // The hall's site office: walls along its two inner sides.
    if (split_hall_ >= 0) {
      const Box ob = rooms_[split_hall_].box;
      const double x0 = ob.min().x(), y1 = ob.max().y();
      const Link l{split_hall_, 0, false};
      const SharedEdge west{{x0, 0}, {x0, y1}}, north{{x0, y1}, {W_, y1}};
      const bool door_west = rng.bernoulli(0.5);
      for (int k = 0; k < 2; ++k) {
        const SharedEdge& e = k == 0 ? west : north;
        const std::string op = (k == 0) == door_west ? opening_on(e, l, rng, g) : "";
        walls_.push_back("{from: " + xy(e.p0.x(), e.p0.y()) + ", to: " + xy(e.p1.x(), e.p1.y()) + ", thickness: " +
                         f3(0.12) + ", appearance: " + wall_appearance(rng) + (op.empty() ? "" : ", openings: [" + op + "]") + "}");
      }
    }
  }

  bool full_side(const SharedEdge& e, int a, int b) const {
    const int axis = std::abs(e.p0.x() - e.p1.x()) < kEps ? 1 : 0;  // the axis the edge runs along
    const double len = e.length();
    return std::abs(rooms_[a].box.sizes()[axis] - len) < kEps || std::abs(rooms_[b].box.sizes()[axis] - len) < kEps;
  }
  void open_edge(const SharedEdge& e, const Link& l, GeneratedWorld& g) {
    const Vector2d c = 0.5 * (e.p0 + e.p1);
    g.openings.push_back({c, e.length(), H_, l.a, l.b, true});
    keep_approach_free(e, c, e.length(), l);
  }
  /// Approach zones on both sides: 1.3 m deep, 0.35 m wider than the opening each side.
  void keep_approach_free(const SharedEdge& e, const Vector2d& c, double w, const Link& l) {
    const Vector2d u = (e.p1 - e.p0) / e.length();
    const Vector2d nrm(-u.y(), u.x());
    for (int room : {l.a, l.b}) {
      Box zone;
      for (double s : {-w / 2 - 0.35, w / 2 + 0.35})
        for (double d : {-1.3, 1.3}) zone.extend(c + u * s + nrm * d);
      rooms_[room].keep_free.push_back(zone);
    }
  }

  /// An opening on edge e for link l; records it in the plan and keeps furniture away from it.
  std::string opening_on(const SharedEdge& e, const Link& l, Rng& rng, GeneratedWorld& g) {
    const double len = e.length();
    const double margin = wall_t_ / 2 + 0.2;
    double w, top;
    if (l.wide) {
      w = std::min(len - 2 * margin, round_to(rng.uniform(1.8, 3.2), 0.05));
      top = H_;
    } else {
      w = std::min(len - 2 * margin, door_width());
      top = door_top_;
    }
    w = std::max(w, std::min(o_.door_min, len - 0.1));
    const double lo = w / 2 + margin, hi = len - w / 2 - margin;
    const double at = hi > lo ? round_to(rng.uniform(lo, hi), 0.05) : len / 2;
    const Vector2d u = (e.p1 - e.p0) / len;
    const Vector2d c = e.p0 + u * at;
    g.openings.push_back({c, w, top, l.a, l.b, l.wide});
    keep_approach_free(e, c, w, l);
    return "{at: " + f3(at) + ", width: " + f3(w) + ", top: " + f3(std::min(top, H_)) + "}";
  }

  // ---- furniture ----------------------------------------------------------------------------
  /// The item's material and colour override by the stated rates (a dark IR absorber, a glossy
  /// specular front) or "" for the appearance's default material.
  std::string material(Rng& rng) const {
    if (rng.bernoulli(o_.ir_absorbing_rate)) return ", color: [25, 25, 28], material: ir_absorbing";
    if (rng.bernoulli(o_.specular_rate)) return ", material: specular";
    return "";
  }

  /// Finds a spot against a wall for a footprint `len` along it by `dep` into the room.
  /// Returns the footprint and the side (0 = south wall, 1 = north, 2 = west, 3 = east).
  std::optional<std::pair<Box, int>> against_wall(Room& r, const Box& in, double len, double dep, Rng& rng) {
    for (int attempt = 0; attempt < 30; ++attempt) {
      const int side = static_cast<int>(rng.below(4));
      const bool along_x = side < 2;
      const double span = along_x ? in.sizes().x() : in.sizes().y();
      const double perp = along_x ? in.sizes().y() : in.sizes().x();
      if (len > span || dep > 0.4 * perp) continue;
      const double u0 = (along_x ? in.min().x() : in.min().y()) + rng.uniform(0, span - len);
      Box fp;
      if (side == 0) fp = Box(Vector2d(u0, in.min().y()), Vector2d(u0 + len, in.min().y() + dep));
      if (side == 1) fp = Box(Vector2d(u0, in.max().y() - dep), Vector2d(u0 + len, in.max().y()));
      if (side == 2) fp = Box(Vector2d(in.min().x(), u0), Vector2d(in.min().x() + dep, u0 + len));
      if (side == 3) fp = Box(Vector2d(in.max().x() - dep, u0), Vector2d(in.max().x(), u0 + len));
      if (!free_for(r, fp, 0.1)) continue;
      r.placed.push_back(fp);
      return std::make_pair(fp, side);
    }
    return std::nullopt;
  }
  bool free_for(const Room& r, const Box& fp, double gap) const {
    for (const auto& k : r.keep_free)
      if (overlaps(k, fp)) return false;
    for (const auto& p : r.placed)
      if (overlaps(p, fp, gap)) return false;
    return true;
  }
  static double yaw_facing_room(int side) {  // local +y (a shelf's back) toward the wall
    return side == 0 ? 180 : side == 1 ? 0 : side == 2 ? 90 : -90;
  }

  void furnish(int index) {
    Room& r = rooms_[index];
    Rng rng(derive_seed(o_.seed, "room." + std::to_string(index)));
    const Box in(r.box.min().array() + (wall_t_ / 2 + 0.03), r.box.max().array() - (wall_t_ / 2 + 0.03));
    const Vector2d c = in.center();
    const Vector2d s = in.sizes();
    // One light per room (halls: a grid).
    if (r.kind == "hall") {
      for (double x = 4; x < W_; x += 8)
        for (double y = 4; y < D_; y += 8) lights_.push_back("{position: " + xyz(x, y, H_ - 0.3) + ", intensity: 0.8, falloff: 10}");
    } else {
      lights_.push_back("{position: " + xyz(c.x(), c.y(), H_ - 0.25) + ", intensity: " + f3(rng.uniform(0.55, 0.8)) + "}");
    }
    const std::string& k = r.kind;
    auto wall_box = [&](const char* label, double len, double dep, double h, const std::string& app) {
      const auto spot = against_wall(r, in, len, dep, rng);
      if (!spot) return;
      const Box& fp = spot->first;
      items_.push_back("{type: box, label: " + std::string(label) + ", center: " +
                       xyz(fp.center().x(), fp.center().y(), h / 2) + ", size: " +
                       xyz(fp.sizes().x(), fp.sizes().y(), h) + ", appearance: " + app + material(rng) + "}");
    };
    auto shelf = [&](double len, double h) {
      const auto spot = against_wall(r, in, len, 0.35, rng);
      if (!spot) return;
      items_.push_back("{type: shelf, position: " + xy(spot->first.center().x(), spot->first.center().y()) +
                       ", yaw: " + f3(yaw_facing_room(spot->second)) + ", size: " + xyz(len, 0.35, h) +
                       ", appearance: [oak, walnut, {pattern: paint, color: [230, 230, 230]}]" + material(rng) + "}");
    };
    auto desk = [&]() {
      const double len = round_to(rng.uniform(1.2, 1.6), 0.1);
      const auto spot = against_wall(r, in, len, 0.7, rng);
      if (!spot) return;
      const auto [fp, side] = *spot;
      const bool along_x = side < 2;
      items_.push_back("{type: table, label: desk, position: " + xy(fp.center().x(), fp.center().y()) + ", yaw: " +
                       f3(along_x ? 0 : 90) + ", size: " + xyz(len, 0.7, 0.74) + ", appearance: [oak, walnut, plaster]" +
                       material(rng) + "}");
      const Vector2d out = side == 0 ? Vector2d(0, 1) : side == 1 ? Vector2d(0, -1) : side == 2 ? Vector2d(1, 0) : Vector2d(-1, 0);
      const Vector2d ch = fp.center() + out * 0.6;
      const double yaw = std::atan2(-out.y(), -out.x()) * 180.0 / 3.14159265358979323846;
      const Box cfp(ch.array() - 0.3, ch.array() + 0.3);
      if (free_for(r, cfp, 0.0) && in.contains(cfp)) {
        r.placed.push_back(cfp);
        items_.push_back("{type: chair, position: " + xy(ch.x(), ch.y()) + ", yaw: " + f3(yaw) + "}");
      }
      if (rng.bernoulli(0.7))
        items_.push_back("{type: box, label: monitor, center: " + xyz(fp.center().x() - out.x() * 0.15, fp.center().y() - out.y() * 0.15, 0.95) +
                         ", size: " + (along_x ? xyz(0.55, 0.05, 0.35) : xyz(0.05, 0.55, 0.35)) +
                         ", appearance: {pattern: paint, color: [20, 20, 20]}, material: specular}");
    };
    auto centre_table = [&](double l, double w) {
      if (l < 0.8 || w < 0.6 || s.x() < l + 2.4 || s.y() < w + 2.4) return;
      for (int attempt = 0; attempt < 10; ++attempt) {
        const Vector2d p(rng.uniform(in.min().x() + l / 2 + 1.1, in.max().x() - l / 2 - 1.1),
                         rng.uniform(in.min().y() + w / 2 + 1.1, in.max().y() - w / 2 - 1.1));
        const Box fp(p - Vector2d(l / 2 + 0.5, w / 2 + 0.5), p + Vector2d(l / 2 + 0.5, w / 2 + 0.5));
        if (!free_for(r, fp, 0.6)) continue;
        r.placed.push_back(fp);
        items_.push_back("{type: table, position: " + xy(p.x(), p.y()) + ", size: " + xyz(l, w, 0.75) +
                         ", appearance: [oak, walnut, {pattern: paint, color: [240, 240, 240]}]" + material(rng) + "}");
        items_.push_back("{type: chair, position: " + xy(p.x() - l / 2 - 0.3, p.y()) + ", yaw: 0}");
        items_.push_back("{type: chair, position: " + xy(p.x() + l / 2 + 0.3, p.y()) + ", yaw: 180}");
        return;
      }
    };
    if (k == "bedroom") {
      const double bw = round_to(rng.uniform(1.0, 1.6), 0.1);
      wall_box("bed", bw, 2.0, 0.5, "[blanket, sofa_fabric, {pattern: fabric, color: [200, 200, 190]}]");
      wall_box("wardrobe", round_to(rng.uniform(1.0, 1.6), 0.1), 0.6, 2.0, "[oak, plaster, walnut]");
      if (rng.bernoulli(0.5)) desk();
    } else if (k == "living") {
      wall_box("sofa", round_to(rng.uniform(1.8, 2.4), 0.1), 0.85, 0.8, "[sofa_fabric, blanket, {pattern: fabric, color: [90, 90, 95]}]");
      shelf(round_to(rng.uniform(0.8, 1.6), 0.1), round_to(rng.uniform(1.6, 2.1), 0.1));
      wall_box("tv_bench", 1.6, 0.45, 0.5, "[walnut, oak]");
      centre_table(round_to(rng.uniform(1.0, 1.6), 0.1), 0.8);
    } else if (k == "kitchen") {
      wall_box("counter", round_to(std::min(s.x(), s.y()) * 0.6, 0.1), 0.6, 0.9, "[tiles_white, oak, plaster]");
      wall_box("fridge", 0.7, 0.7, 1.8, "[{pattern: paint, color: [235, 235, 235]}, {pattern: paint, color: [120, 120, 125]}]");
      centre_table(1.2, 0.8);
    } else if (k == "bathroom") {
      wall_box("bathtub", 1.6, 0.75, 0.6, "[tiles_white, {pattern: paint, color: [245, 245, 245]}]");
      const Box fp(Vector2d(in.min().x(), c.y() - 0.3), Vector2d(in.min().x() + 0.05, c.y() + 0.3));
      if (free_for(r, fp, 0.0))
        items_.push_back("{type: box, label: mirror, center: " + xyz(in.min().x() + 0.02, c.y(), 1.5) +
                         ", size: [0.03, 0.6, 0.8], appearance: {pattern: paint, color: [200, 210, 215]}, material: specular}");
    } else if (k == "study" || k == "office") {
      desk();
      if (rng.bernoulli(0.6)) desk();
      shelf(round_to(rng.uniform(0.8, 1.4), 0.1), round_to(rng.uniform(1.6, 2.0), 0.1));
      if (rng.bernoulli(0.5)) wall_box("cabinet", 0.8, 0.5, 1.1, "[plaster, concrete, oak]");
    } else if (k == "meeting") {
      centre_table(round_to(std::min(2.4, s.x() - 2.4), 0.1), round_to(std::min(1.2, s.y() - 2.4), 0.1));
      shelf(1.2, 1.2);
    } else if (k == "storage") {
      shelf(round_to(rng.uniform(1.0, 2.0), 0.1), round_to(std::min(H_ - 0.3, rng.uniform(1.8, 2.3)), 0.1));
      shelf(round_to(rng.uniform(1.0, 2.0), 0.1), round_to(std::min(H_ - 0.3, rng.uniform(1.8, 2.3)), 0.1));
      wall_box("crate", 0.6, 0.6, 0.6, "[noise, oak]");
    } else if (k == "corridor" || k == "hallway") {
      if (std::min(s.x(), s.y()) >= 1.8 && rng.bernoulli(0.5)) wall_box("cabinet", 0.8, 0.35, 1.0, "[oak, plaster]");
    }
    // Posters on walls: textured patches on otherwise plain walls.
    for (int p = 0, n = static_cast<int>(rng.below(3)); p < n; ++p) {
      const int side = static_cast<int>(rng.below(4));
      const double wdt = round_to(rng.uniform(0.5, 1.2), 0.1);
      if ((side < 2 ? s.x() : s.y()) < wdt + 0.4) continue;
      const double u = side < 2 ? rng.uniform(in.min().x() + wdt / 2, in.max().x() - wdt / 2)
                                : rng.uniform(in.min().y() + wdt / 2, in.max().y() - wdt / 2);
      const double z = rng.uniform(1.3, std::min(1.8, H_ - 0.6));
      const char* facing[] = {"+y", "-y", "+x", "-x"};
      const double px = side == 2 ? in.min().x() - 0.02 : side == 3 ? in.max().x() + 0.02 : u;
      const double py = side == 0 ? in.min().y() - 0.02 : side == 1 ? in.max().y() + 0.02 : u;
      const Box fp(Vector2d(px, py).array() - wdt / 2, Vector2d(px, py).array() + wdt / 2);
      if (!free_for(r, fp, 0.0)) continue;
      items_.push_back("{type: poster, center: " + xyz(px, py, z) + ", size: " + xy(wdt, wdt * 0.7) + ", facing: " +
                       facing[side] + "}");
    }
    // Thin structures at the stated rate (poles, lamps, leaning bars), in free floor space.
    const bool passage = k == "corridor" || k == "hallway";
    double expected = passage ? 0.0 : o_.thin_rate * (k == "hall" ? 6.0 : 1.0);
    int thin = static_cast<int>(expected);
    if (rng.bernoulli(expected - thin)) ++thin;
    for (int t = 0; t < thin; ++t) {
      for (int attempt = 0; attempt < 20; ++attempt) {
        const Vector2d p(rng.uniform(in.min().x() + 0.3, in.max().x() - 0.3), rng.uniform(in.min().y() + 0.3, in.max().y() - 0.3));
        const Box fp(p.array() - 0.35, p.array() + 0.35);
        if (!in.contains(fp) || !free_for(r, fp, 0.2)) continue;
        r.placed.push_back(fp);
        const auto what = rng.below(3);
        if (what == 0)
          items_.push_back("{type: pole, position: " + xy(p.x(), p.y()) + ", radius: " + f3(rng.uniform(0.02, 0.05)) + "}");
        else if (what == 1)
          items_.push_back("{type: cylinder, label: lamp, base: " + xy(p.x(), p.y()) + ", height: " + f3(rng.uniform(1.3, 1.8)) +
                           ", radius: 0.03, appearance: {pattern: paint, color: [40, 40, 40]}}");
        else
          items_.push_back("{type: bar, from: " + xyz(p.x() - 0.25, p.y(), 0) + ", to: " + xyz(p.x() + 0.25, p.y(), 1.8) +
                           ", radius: 0.02}");
        break;
      }
    }
    // Clutter on the floor at the stated density (the layout's sampler keeps it off doorways).
    if (k != "corridor" && k != "hallway" && o_.clutter_density > 0) {
      const double mean = o_.clutter_density * s.prod() / 10.0;
      const int hi = static_cast<int>(std::ceil(mean * 1.5));
      clutter_.push_back("{region: {min: " + xy(in.min().x() + 0.2, in.min().y() + 0.2) + ", max: " +
                         xy(in.max().x() - 0.2, in.max().y() - 0.2) + "}, count: [" +
                         std::to_string(static_cast<int>(mean * 0.5)) + ", " + std::to_string(hi) + "], types: " +
                         (k == "hall" ? "[box, cylinder]" : "[box, cylinder, chair]") + ", size: " +
                         (k == "hall" ? "[0.5, 1.2]" : "[0.2, 0.5]") + ", clearance: 0.3}");
    }
    // Keep the clutter sampler out of the door approaches as well as the furniture.
    for (const auto& z : r.keep_free)
      keep_clear_.push_back("{min: " + xyz(z.min().x(), z.min().y(), 0) + ", max: " + xyz(z.max().x(), z.max().y(), H_) + "}");
  }

  // ---- text ---------------------------------------------------------------------------------
  std::string text(const std::string& name) const {
    std::string t;
    t += "# Generated by augplan's world generator (family " + std::string(to_string(o_.family)) + ", seed " +
         std::to_string(o_.seed) + "); docs/worlds.md, \"Generated worlds\".\n";
    t += "name: " + name + "\n";
    t += "description: generated " + std::string(to_string(o_.family)) + " " + f3(W_) + " x " + f3(D_) + " x " + f3(H_) + " m, " +
         std::to_string(rooms_.size()) + " rooms\n";
    t += "appearances:\n"
         "  oak: {pattern: wood, color: [170, 120, 70]}\n"
         "  walnut: {pattern: wood, color: [110, 70, 45]}\n"
         "  plaster: {pattern: paint, color: [225, 220, 205]}\n"
         "  plaster_warm: {pattern: paint, color: [235, 215, 190]}\n"
         "  plaster_blue: {pattern: paint, color: [175, 195, 215]}\n"
         "  wallpaper: {pattern: fabric, color: [200, 190, 170]}\n"
         "  panel_wood: {pattern: wood, color: [190, 150, 110]}\n"
         "  blanket: {pattern: fabric, color: [60, 90, 150]}\n"
         "  sofa_fabric: {pattern: fabric, color: [150, 60, 50]}\n"
         "  concrete: {pattern: noise, color: [165, 160, 150]}\n"
         "  tiles_white: {pattern: tiles, color: [215, 215, 210]}\n";
    t += "randomize: {position: 0.0, color: 0.15, light_intensity: 0.25, light_position: 0.3, ambient: 0.08}\n";
    t += "ambient: 0.35\n";
    t += "shell:\n  min: [0, 0, 0]\n  max: " + xyz(W_, D_, H_) + "\n  thickness: 0.2\n";
    t += o_.family == WorldFamily::Hall ? "  floor: concrete\n  walls: [concrete, {pattern: paint, color: [200, 200, 195]}]\n"
                                        : "  floor: [oak, tiles_white, concrete, walnut]\n  walls: [plaster, plaster_warm, wallpaper]\n";
    t += "  ceiling: {appearance: plaster}\n";
    auto list = [&t](const char* key, const std::vector<std::string>& v) {
      if (v.empty()) return;
      t += std::string(key) + ":\n";
      for (const auto& s : v) t += "  - " + s + "\n";
    };
    list("walls", walls_);
    std::vector<std::string> objects = hall_items_;
    for (const auto& b : solids_)
      objects.push_back("{type: box, label: exterior, center: " + xyz(b.center().x(), b.center().y(), H_ / 2) + ", size: " +
                        xyz(b.sizes().x(), b.sizes().y(), H_) + ", appearance: plaster}");
    objects.insert(objects.end(), items_.begin(), items_.end());
    list("objects", objects);
    list("clutter", clutter_);
    list("keep_clear", keep_clear_);
    list("lights", lights_);
    return t;
  }

  GeneratorOptions o_;
  Rng rng_;
  double W_ = 0, D_ = 0, H_ = 0, wall_t_ = 0.12, door_top_ = 2.1;
  std::vector<Room> rooms_;
  std::vector<Link> links_;
  std::vector<Box> solids_;
  int split_hall_ = -1;  // the hall's site office room (it stands inside the hall: its two walls are emitted apart)
  std::vector<std::string> walls_, items_, hall_items_, clutter_, keep_clear_, lights_;
};

}  // namespace

const char* to_string(WorldFamily f) {
  switch (f) {
    case WorldFamily::Apartment: return "apartment";
    case WorldFamily::Office: return "office";
    case WorldFamily::House: return "house";
    case WorldFamily::Hall: return "hall";
  }
  return "?";
}

std::vector<std::string> world_family_names() { return {"apartment", "office", "house", "hall"}; }

WorldFamily world_family_from(std::string_view name) {
  for (auto f : {WorldFamily::Apartment, WorldFamily::Office, WorldFamily::House, WorldFamily::Hall})
    if (name == to_string(f)) return f;
  throw GeneratorError("generator", "unknown world family '" + std::string(name) +
                                        "' (expected one of: apartment, office, house, hall)");
}

void validate(const GeneratorOptions& o) {
  const FamilyLimits L = limits_of(o.family);
  const std::string fam = to_string(o.family);
  auto range = [&](const char* key, double v, double lo, double hi, bool zero_ok) {
    if (zero_ok && v == 0.0) return;
    if (!std::isfinite(v) || v < lo || v > hi)
      throw GeneratorError(key, fmt::format("{} is outside [{}, {}] m for family {}{}", v, lo, hi, fam,
                                            zero_ok ? " (0 = drawn from the family's range)" : ""));
  };
  range("generator_width", o.width, L.w_min, L.w_max, true);
  range("generator_depth", o.depth, L.d_min, L.d_max, true);
  range("generator_height", o.height, L.h_min, L.h_max, true);
  if (!(o.door_min >= 0.8 && o.door_min <= 3.0)) throw GeneratorError("door_width", fmt::format("minimum {} m is outside [0.8, 3]", o.door_min));
  if (!(o.door_max >= o.door_min && o.door_max <= 3.0))
    throw GeneratorError("door_width", fmt::format("maximum {} m must lie in [minimum {}, 3]", o.door_max, o.door_min));
  auto rate = [](const char* key, double v, double hi) {
    if (!(v >= 0.0 && v <= hi)) throw GeneratorError(key, fmt::format("{} is outside [0, {}]", v, hi));
  };
  rate("textureless_rate", o.textureless_rate, 1.0);
  rate("ir_absorbing_rate", o.ir_absorbing_rate, 1.0);
  rate("specular_rate", o.specular_rate, 1.0);
  rate("thin_rate", o.thin_rate, 5.0);
  rate("clutter_density", o.clutter_density, 10.0);
}

GeneratedWorld generate_world(const GeneratorOptions& options) {
  validate(options);
  return Generator(options).run();
}

Scene generated_scene(const GeneratorOptions& options) {
  const GeneratedWorld g = generate_world(options);
  try {
    return parse_layout(g.layout, "generated:" + g.name, options.seed);
  } catch (const LayoutError& e) {
    // A generator bug, not a user error: say which world so that it can be reproduced.
    throw std::logic_error(std::string("world generator produced an invalid layout for ") + g.name + ": " + e.what());
  }
}

}  // namespace augplan::sim
