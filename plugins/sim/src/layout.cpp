// Layout YAML -> Scene. The format is documented in docs/worlds.md; every key is checked so
// that a typo is an error naming file:line:column rather than a silently different world.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include "augplan/input_checks.hpp"
#include "augplan/rng.hpp"
#include "augplan/runtime/config_node.hpp"
#include "augplan/runtime/diagnostics.hpp"
#include "augplan/sim/layout.hpp"
#include "augplan/sim/mesh_io.hpp"

namespace augplan::sim {
namespace detail {
const std::vector<std::pair<std::string_view, std::string_view>>& builtin_layout_table();
}

namespace {

namespace fs = std::filesystem;
using Eigen::Vector2d;
using Eigen::Vector3d;
constexpr double kDeg = 3.14159265358979323846 / 180.0;
// Object sizes are bounded like positions: an indoor object larger than 1 km is a typo, and a
// shelf or railing that large fills with billions of parts.
constexpr double kMaxObjectSize = 1e3;  // m
constexpr int kMaxClutterCount = 10000;
constexpr int kMaxRailingPosts = 10000;

Eigen::Matrix3d rot_z(double yaw) { return Eigen::AngleAxisd(yaw, Vector3d::UnitZ()).toRotationMatrix(); }
Eigen::Matrix3d rot_rpy(const Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Vector3d::UnitX()))
      .toRotationMatrix();
}

bool boxes_overlap(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b) {
  return (a.min().array() < b.max().array()).all() && (b.min().array() < a.max().array()).all();
}

/// Appearance and material of a surface before the object's geometry is known.
struct Surface {
  Appearance appearance;
  std::optional<Material> material;
  Material resolved() const { return material ? *material : default_material(appearance.pattern); }
};

class LayoutParser {
 public:
  LayoutParser(std::string source, std::uint64_t seed, fs::path base_dir)
      : source_(std::move(source)), seed_(seed), canonical_(seed == 0), base_dir_(std::move(base_dir)) {}

  Scene parse(const std::string& text) {
    ConfigNode root;
    try {
      root = parse_yaml(text, source_);
    } catch (const ConfigError& e) {
      throw LayoutError(e.what());
    }
    if (!root.is_map()) fail(root, std::string("a layout must be a mapping, got ") + root.kind_name());
    check_keys(root, {"name", "description", "appearances", "randomize", "ambient", "lights", "shell",
                      "walls", "objects", "clutter", "keep_clear"},
               "the layout");
    Scene scene;
    if (auto* n = root.find("name")) scene.name = str(*n);
    if (auto* n = root.find("appearances")) {
      if (!n->is_map()) fail(*n, "'appearances' must map names to appearances");
      for (const auto& e : n->entries()) palette_[e.key] = &e.value;
    }
    if (auto* n = root.find("randomize")) parse_randomize(*n);
    if (auto* n = root.find("keep_clear")) {
      for (const auto& item : seq(*n, "keep_clear")) {
        check_keys(item, {"min", "max"}, "a keep_clear box");
        const Vector3d lo = position(need(item, "min"), "min"), hi = position(need(item, "max"), "max");
        if (!((hi - lo).array() > 0).all()) fail(item, "keep_clear: max must exceed min in x, y and z");
        keep_out_.emplace_back(lo, hi);
      }
    }
    if (auto* n = root.find("shell")) parse_shell(*n, scene);
    if (auto* n = root.find("walls"))
      for (const auto& w : seq(*n, "walls")) parse_wall(w, scene);
    if (auto* n = root.find("objects")) {
      int index = 0;
      for (const auto& o : seq(*n, "objects")) parse_object(o, scene, index++);
    }
    if (auto* n = root.find("clutter")) {
      int index = 0;
      for (const auto& c : seq(*n, "clutter")) parse_clutter(c, scene, index++);
    }
    Rng light_rng(derive_seed(seed_, "lights"));
    scene.ambient = 0.35;
    if (auto* n = root.find("ambient")) scene.ambient = number(*n, "ambient", 0.0, 1.0);
    if (!canonical_ && ambient_jitter_ > 0)
      scene.ambient = std::clamp(scene.ambient + light_rng.uniform(-1, 1) * ambient_jitter_, 0.05, 1.0);
    if (auto* n = root.find("lights")) {
      for (const auto& l : seq(*n, "lights")) {
        check_keys(l, {"position", "intensity", "falloff"}, "a light");
        PointLight light;
        light.position = position(need(l, "position"), "position");
        if (auto* v = l.find("intensity")) light.intensity = number(*v, "intensity", 0.0, 10.0);
        if (auto* v = l.find("falloff")) light.falloff = number(*v, "falloff", 1e-3, 1e6);
        scene.lights.push_back(light);
      }
    }
    if (scene.lights.empty()) add_default_lights(scene);
    if (!canonical_) {
      for (auto& l : scene.lights) {
        l.intensity = std::max(0.0, l.intensity * (1.0 + light_rng.uniform(-1, 1) * light_intensity_jitter_));
        for (int k = 0; k < 2; ++k) l.position[k] += light_rng.uniform(-1, 1) * light_position_jitter_;
      }
    }
    if (scene.objects.empty()) fail(root, "the layout defines no geometry (expected shell, walls or objects)");
    return scene;
  }

 private:
  // ---- errors and scalar conversion -------------------------------------------------------
  static std::string num(double v) {
    std::ostringstream ss;
    ss << v;
    return ss.str();
  }
  [[noreturn]] void fail(const ConfigNode& n, const std::string& msg) const {
    throw LayoutError(n.location().str() + ": " + msg);
  }
  [[noreturn]] void fail_at(const Location& loc, const std::string& msg) const {
    throw LayoutError(loc.str() + ": " + msg);
  }
  void check_keys(const ConfigNode& map, std::vector<std::string> allowed, const std::string& what) const {
    if (!map.is_map()) fail(map, "expected a mapping for " + what + ", got " + map.kind_name());
    for (const auto& e : map.entries()) {
      if (std::find(allowed.begin(), allowed.end(), e.key) != allowed.end()) continue;
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail_at(e.key_location, "unknown key '" + e.key + "' in " + what + did_you_mean(e.key, allowed) +
                                  " (allowed: " + list + ")");
    }
  }
  const ConfigNode& need(const ConfigNode& map, const char* key) const {
    const ConfigNode* n = map.find(key);
    if (!n) fail(map, std::string("missing required key '") + key + "'");
    return *n;
  }
  const std::vector<ConfigNode>& seq(const ConfigNode& n, const std::string& what) const {
    if (!n.is_sequence()) fail(n, "'" + what + "' must be a list, got " + n.kind_name());
    return n.items();
  }
  std::string str(const ConfigNode& n) const {
    if (!n.is_scalar()) fail(n, std::string("expected a string, got ") + n.kind_name());
    return n.text();
  }
  double number(const ConfigNode& n, const std::string& what,
                double lo = -std::numeric_limits<double>::infinity(),
                double hi = std::numeric_limits<double>::infinity()) const {
    if (!n.is_scalar()) fail(n, what + ": expected a number, got " + n.kind_name());
    double v;
    std::size_t used = 0;
    try {
      v = std::stod(n.text(), &used);
    } catch (const std::exception&) {
      fail(n, what + ": expected a number, got '" + n.text() + "'");
    }
    if (used != n.text().size() || !std::isfinite(v))
      fail(n, what + ": expected a number, got '" + n.text() + "'");
    if (v < lo || v > hi) {
      std::ostringstream ss;
      ss << what << ": " << v << " is out of range [" << lo << ", " << hi << "]";
      fail(n, ss.str());
    }
    return v;
  }
  bool boolean(const ConfigNode& n, const std::string& what) const {
    const std::string t = str(n);
    if (t == "true" || t == "yes" || t == "on") return true;
    if (t == "false" || t == "no" || t == "off") return false;
    fail(n, what + ": expected true or false, got '" + t + "'");
  }
  std::vector<double> numbers(const ConfigNode& n, const std::string& what) const {
    if (!n.is_sequence()) fail(n, what + ": expected a list of numbers, got " + n.kind_name());
    std::vector<double> out;
    for (const auto& i : n.items()) out.push_back(number(i, what));
    return out;
  }
  /// A whole number in [lo, hi]: a count of 2.5 is an error, not 2.
  int integer(const ConfigNode& n, const std::string& what, int lo, int hi) const {
    const double v = number(n, what, lo, hi);
    if (v != std::floor(v)) fail(n, what + ": expected an integer, got '" + n.text() + "'");
    return static_cast<int>(v);
  }
  Vector3d vec3(const ConfigNode& n, const std::string& what) const {
    const auto v = numbers(n, what);
    if (v.size() != 3) fail(n, what + ": expected [x, y, z], got " + std::to_string(v.size()) + " numbers");
    return {v[0], v[1], v[2]};
  }
  InputSource source(const ConfigNode& n, const std::string& what) const {
    return {n.location().file, n.location().line, what};
  }
  /// [x, y, z] within kMaxCoordinate (the shared check: geometry farther out aborts Embree).
  Vector3d position(const ConfigNode& n, const std::string& what) const {
    return check_position(vec3(n, what), source(n, what));
  }
  /// A position [x, y] (z = default_z) or [x, y, z].
  Vector3d point(const ConfigNode& n, const std::string& what, double default_z) const {
    const auto v = numbers(n, what);
    if (v.size() != 2 && v.size() != 3)
      fail(n, what + ": expected [x, y] or [x, y, z], got " + std::to_string(v.size()) + " numbers");
    return check_position({v[0], v[1], v.size() == 3 ? v[2] : default_z}, source(n, what));
  }
  /// `count` extents, each in (0, kMaxObjectSize] m.
  std::vector<double> extents(const ConfigNode& n, const std::string& what, std::size_t count) const {
    const auto v = numbers(n, what);
    if (v.size() != count)
      fail(n, what + ": expected " + std::to_string(count) + " numbers, got " + std::to_string(v.size()));
    for (double x : v) {
      if (!(x > 0)) fail(n, what + ": every extent must be positive, got " + num(x));
      if (x > kMaxObjectSize) fail(n, what + ": " + num(x) + " m is out of range (0, " + num(kMaxObjectSize) + "] m");
    }
    return v;
  }
  Vector3d size3(const ConfigNode& n) const {
    const auto v = extents(n, "size", 3);
    return {v[0], v[1], v[2]};
  }
  double opt_number(const ConfigNode& map, const char* key, double def, double lo = -kMaxCoordinate,
                    double hi = kMaxCoordinate) const {
    const ConfigNode* n = map.find(key);
    return n ? number(*n, key, lo, hi) : def;
  }
  Bgr color(const ConfigNode& n) const {
    const auto v = numbers(n, "color");
    if (v.size() != 3) fail(n, "color: expected [r, g, b] with values 0..255");
    for (double c : v)
      if (c < 0 || c > 255) fail(n, "color: values must be in 0..255");
    return {static_cast<std::uint8_t>(v[2]), static_cast<std::uint8_t>(v[1]), static_cast<std::uint8_t>(v[0])};
  }

  /// [r, g, b] or a list of such colours (a choice).
  Bgr color_choice(const ConfigNode& n, Rng& rng) const {
    if (n.is_sequence() && !n.items().empty() && n.items()[0].is_sequence()) return color(choose(n, rng));
    return color(n);
  }

  /// A list means "one of these": the first for the canonical layout, else a random one.
  const ConfigNode& choose(const ConfigNode& n, Rng& rng) const {
    if (!n.is_sequence()) return n;
    if (n.items().empty()) fail(n, "an empty list of choices");
    return canonical_ ? n.items().front() : n.items()[rng.below(n.items().size())];
  }

  // ---- appearance ----------------------------------------------------------------------
  Appearance appearance(const ConfigNode& spec, Rng& rng, int depth = 0) const {
    const ConfigNode& n = choose(spec, rng);
    if (depth > 8) fail(n, "appearance palette entries refer to each other in a loop");
    Appearance a;
    if (n.is_scalar()) {
      auto it = palette_.find(n.text());
      if (it != palette_.end()) return appearance(*it->second, rng, depth + 1);
      auto p = pattern_from_string(n.text());
      if (!p) {
        std::vector<std::string> names = {"paint", "wood", "fabric", "poster", "tiles", "noise", "checker"};
        for (const auto& [k, v] : palette_) names.push_back(k);
        fail(n, "unknown appearance '" + n.text() + "'" + did_you_mean(n.text(), names) +
                    " (expected a pattern: paint, wood, fabric, poster, tiles, noise, checker, or a name from 'appearances')");
      }
      a.pattern = *p;
      a.color = default_color(*p);
      return a;
    }
    check_keys(n, {"pattern", "color", "scale", "base"}, "an appearance");
    if (auto* b = n.find("base")) a = appearance(*b, rng, depth + 1);
    if (auto* p = n.find("pattern")) {
      auto pat = pattern_from_string(str(*p));
      if (!pat) fail(*p, "unknown pattern '" + p->text() + "' (expected paint, wood, fabric, poster, tiles, noise or checker)");
      a.pattern = *pat;
      if (!n.find("color") && !n.find("base")) a.color = default_color(*pat);
    }
    if (auto* c = n.find("color")) a.color = color_choice(*c, rng);
    if (auto* s = n.find("scale")) a.scale = number(*s, "scale", 1e-3, 1e3);
    return a;
  }
  static Bgr default_color(Pattern p) {
    switch (p) {
      case Pattern::Wood: return {70, 120, 170};
      case Pattern::Fabric: return {150, 90, 60};
      case Pattern::Poster: return {200, 200, 200};
      case Pattern::Tiles: return {200, 205, 210};
      case Pattern::Noise: return {140, 150, 160};
      case Pattern::Checker: return {230, 230, 230};
      case Pattern::Paint: break;
    }
    return {200, 200, 200};
  }
  Material material(const ConfigNode& spec, Rng& rng) const {
    const ConfigNode& n = choose(spec, rng);
    const std::string t = str(n);
    if (t == "textured") return Material::Textured;
    if (t == "textureless") return Material::Textureless;
    if (t == "ir_absorbing") return Material::IrAbsorbing;
    if (t == "specular") return Material::Specular;
    fail(n, "unknown material '" + t + "'" +
                did_you_mean(t, {"textured", "textureless", "ir_absorbing", "specular"}) +
                " (expected textured, textureless, ir_absorbing or specular)");
  }
  /// `appearance`, `color` and `material` keys of `map` (any may be absent).
  Surface surface(const ConfigNode& map, Rng& rng, const Surface& def,
                  const char* app_key = "appearance", const char* mat_key = "material") const {
    Surface s = def;
    if (auto* a = map.find(app_key)) {
      s.appearance = appearance(*a, rng);
      if (!map.find(mat_key)) s.material.reset();
    }
    if (std::string(app_key) == "appearance")
      if (auto* c = map.find("color")) s.appearance.color = color_choice(*c, rng);
    if (auto* m = map.find(mat_key)) s.material = material(*m, rng);
    return s;
  }
  /// A surface given as an appearance spec or a map {appearance, color, material}.
  Surface surface_spec(const ConfigNode& n, Rng& rng, const Surface& def) const {
    if (n.is_map() && !n.find("pattern") && !n.find("base")) {
      check_keys(n, {"appearance", "color", "material"}, "a surface");
      return surface(n, rng, def);
    }
    Surface s;
    s.appearance = appearance(n, rng);
    return s;
  }
  void jitter_color(Appearance& a, Rng& rng) const {
    if (canonical_ || color_jitter_ <= 0) return;
    const double f = 1.0 + rng.uniform(-1, 1) * color_jitter_;
    for (int i = 0; i < 3; ++i) {
      const double c = a.color[i] * f * (1.0 + rng.uniform(-0.5, 0.5) * color_jitter_);
      a.color[i] = static_cast<std::uint8_t>(std::clamp(c, 0.0, 255.0));
    }
  }

  // ---- objects -------------------------------------------------------------------------
  void add(Scene& scene, Object o, const Surface& s, const std::string& label) {
    o.appearance = s.appearance;
    o.appearance.seed = static_cast<std::uint32_t>(derive_seed(seed_, "appearance." + std::to_string(scene.objects.size())));
    o.material = s.resolved();
    o.label = label;
    scene.objects.push_back(std::move(o));
  }

  void parse_randomize(const ConfigNode& n) {
    check_keys(n, {"position", "color", "light_intensity", "light_position", "ambient"}, "'randomize'");
    position_jitter_scale_ = opt_number(n, "position", 1.0, 0.0, 100.0);
    color_jitter_ = opt_number(n, "color", 0.15, 0.0, 1.0);
    light_intensity_jitter_ = opt_number(n, "light_intensity", 0.25, 0.0, 1.0);
    light_position_jitter_ = opt_number(n, "light_position", 0.5, 0.0, 100.0);
    ambient_jitter_ = opt_number(n, "ambient", 0.08, 0.0, 1.0);
  }

  void parse_shell(const ConfigNode& n, Scene& scene) {
    check_keys(n, {"min", "max", "thickness", "floor", "ceiling", "walls"}, "'shell'");
    const Vector3d lo = position(need(n, "min"), "min"), hi = position(need(n, "max"), "max");
    if (!((hi - lo).array() > 0).all()) fail(n, "shell: max must exceed min in x, y and z");
    const double t = opt_number(n, "thickness", 0.2, 0.01, 10.0);
    floor_z_ = lo.z();
    ceiling_z_ = hi.z();
    Rng rng(derive_seed(seed_, "shell"));
    Surface floor_s{{Pattern::Wood, default_color(Pattern::Wood), 1.0, 0}, {}};
    Surface ceil_s{{Pattern::Paint, {235, 235, 235}, 1.0, 0}, {}};
    Surface wall_s{{Pattern::Paint, {200, 210, 215}, 1.0, 0}, {}};
    bool ceiling = true;
    if (auto* f = n.find("floor")) floor_s = surface_spec(*f, rng, floor_s);
    if (auto* c = n.find("ceiling")) {
      if (c->is_scalar() && (c->text() == "false" || c->text() == "true")) ceiling = c->text() == "true";
      else ceil_s = surface_spec(*c, rng, ceil_s);
    }
    if (auto* w = n.find("walls")) wall_s = surface_spec(*w, rng, wall_s);
    jitter_color(floor_s.appearance, rng);
    jitter_color(wall_s.appearance, rng);
    const Vector3d c = 0.5 * (lo + hi), size = hi - lo;
    const Vector3d outer(size.x() + 2 * t, size.y() + 2 * t, 0);
    add(scene, make_box({c.x(), c.y(), lo.z() - t / 2}, {outer.x(), outer.y(), t}), floor_s, "floor");
    if (ceiling) add(scene, make_box({c.x(), c.y(), hi.z() + t / 2}, {outer.x(), outer.y(), t}), ceil_s, "ceiling");
    add(scene, make_box({lo.x() - t / 2, c.y(), c.z()}, {t, outer.y(), size.z()}), wall_s, "wall");
    add(scene, make_box({hi.x() + t / 2, c.y(), c.z()}, {t, outer.y(), size.z()}), wall_s, "wall");
    add(scene, make_box({c.x(), lo.y() - t / 2, c.z()}, {size.x(), t, size.z()}), wall_s, "wall");
    add(scene, make_box({c.x(), hi.y() + t / 2, c.z()}, {size.x(), t, size.z()}), wall_s, "wall");
    have_shell_ = true;
    shell_lo_ = lo;
    shell_hi_ = hi;
  }

  void parse_wall(const ConfigNode& n, Scene& scene) {
    check_keys(n, {"from", "to", "thickness", "height", "bottom", "openings", "appearance", "color", "material"},
               "a wall");
    const Vector3d a = point(need(n, "from"), "from", 0), b = point(need(n, "to"), "to", 0);
    const Vector2d d2 = (b - a).head<2>();
    const double len = d2.norm();
    if (!(len > 1e-6)) fail(n, "wall: 'from' and 'to' coincide");
    const double t = opt_number(n, "thickness", 0.15, 0.005, 10.0);
    const double bottom = opt_number(n, "bottom", floor_z_);
    const double top = bottom + opt_number(n, "height", ceiling_z_ - floor_z_, 0.01, 1e3);
    Rng rng(derive_seed(seed_, "wall." + std::to_string(wall_index_++)));
    Surface s = surface(n, rng, {{Pattern::Paint, {200, 210, 215}, 1.0, 0}, {}});
    jitter_color(s.appearance, rng);
    const Vector2d u = d2 / len;
    const double yaw = std::atan2(u.y(), u.x());
    // Openings split the wall into full-height pieces plus a sill and a lintel per opening.
    struct Opening { double s0, s1, z0, z1; };
    std::vector<Opening> openings;
    if (auto* os = n.find("openings")) {
      for (const auto& o : seq(*os, "openings")) {
        check_keys(o, {"at", "width", "bottom", "top"}, "an opening");
        const double at = number(need(o, "at"), "at", 0, len);
        const double w = opt_number(o, "width", 0.9, 0.05, len);
        Opening op{at - w / 2, at + w / 2, bottom + opt_number(o, "bottom", 0.0, 0.0, 1e3),
                   bottom + opt_number(o, "top", 2.1, 0.0, 1e3)};
        if (op.s0 < -1e-9 || op.s1 > len + 1e-9) fail(o, "opening extends beyond the wall's ends");
        if (op.z1 <= op.z0) fail(o, "opening: top must be above bottom");
        openings.push_back(op);
        // Keep clutter out of the passage on both sides of the wall.
        const Vector3d mid = a + (b - a) * (at / len);
        const Vector3d nrm(-u.y(), u.x(), 0);
        Eigen::AlignedBox3d keep;
        for (double sa : {-w / 2 - 0.2, w / 2 + 0.2})
          for (double sn : {-0.8, 0.8}) keep.extend(mid + Vector3d(u.x(), u.y(), 0) * sa + nrm * sn);
        keep.min().z() = op.z0;
        keep.max().z() = op.z1;
        keep_out_.push_back(keep);
      }
    }
    std::sort(openings.begin(), openings.end(), [](auto& x, auto& y) { return x.s0 < y.s0; });
    for (std::size_t i = 1; i < openings.size(); ++i)
      if (openings[i].s0 < openings[i - 1].s1) fail(n, "wall openings overlap");
    const Eigen::Matrix3d R = rot_z(yaw);
    auto piece = [&](double s0, double s1, double z0, double z1) {
      if (s1 - s0 < 1e-6 || z1 - z0 < 1e-6) return;
      const Vector2d mid = a.head<2>() + u * (0.5 * (s0 + s1));
      add(scene, make_box({mid.x(), mid.y(), 0.5 * (z0 + z1)}, {s1 - s0, t, z1 - z0}, R), s, "wall");
    };
    // Ends extend by half the thickness so that walls meeting at a corner close it.
    double start = -t / 2;
    for (const auto& o : openings) {
      piece(start, o.s0, bottom, top);
      piece(o.s0, o.s1, bottom, std::min(o.z0, top));
      piece(o.s0, o.s1, std::max(o.z1, bottom), top);
      start = o.s1;
    }
    piece(start, len + t / 2, bottom, top);
  }

  /// Parts built in world coordinates, then jittered as one rigid body.
  struct Parts {
    std::vector<std::pair<Object, Surface>> items;
    void add(Object o, const Surface& s) { items.emplace_back(std::move(o), s); }
  };

  void build_table(const ConfigNode* n, Parts& p, Vector3d pos, double yaw, Vector3d size,
                   const Surface& top_s, const Surface& leg_s, double top_t = 0.04, double leg = 0.05) {
    (void)n;
    const Eigen::Matrix3d R = rot_z(yaw);
    p.add(make_box(pos + Vector3d(0, 0, size.z() - top_t / 2), {size.x(), size.y(), top_t}, R), top_s);
    for (int sx : {-1, 1})
      for (int sy : {-1, 1}) {
        const Vector3d off(sx * (size.x() / 2 - leg), sy * (size.y() / 2 - leg), (size.z() - top_t) / 2);
        p.add(make_box(pos + R * off, {leg, leg, size.z() - top_t}, R), leg_s);
      }
  }
  void build_chair(Parts& p, Vector3d pos, double yaw, double seat_h, double w, double back_h,
                   const Surface& seat_s, const Surface& frame_s) {
    const Eigen::Matrix3d R = rot_z(yaw);
    const double r = 0.015, seat_t = 0.04;
    for (int sx : {-1, 1})
      for (int sy : {-1, 1}) {
        const Vector3d f = pos + R * Vector3d(sx * (w / 2 - 0.03), sy * (w / 2 - 0.03), 0);
        p.add(make_cylinder(f, f + Vector3d(0, 0, seat_h - seat_t), r), frame_s);
      }
    p.add(make_box(pos + Vector3d(0, 0, seat_h - seat_t / 2), {w, w, seat_t}, R), seat_s);
    // The back rest is at local -x (the chair faces +x of its yaw).
    p.add(make_box(pos + R * Vector3d(-w / 2 + 0.015, 0, seat_h + back_h / 2), {0.03, w, back_h}, R), seat_s);
  }
  void build_shelf(Parts& p, Vector3d pos, double yaw, Vector3d size, int shelves, double fill,
                   const Surface& s, const ConfigNode* item_apps, Rng& rng) {
    const Eigen::Matrix3d R = rot_z(yaw);
    const double b = 0.02;
    const double w = size.x(), d = size.y(), h = size.z();
    for (int sx : {-1, 1}) p.add(make_box(pos + R * Vector3d(sx * (w / 2 - b / 2), 0, h / 2), {b, d, h}, R), s);
    p.add(make_box(pos + R * Vector3d(0, d / 2 - b / 4, h / 2), {w, b / 2, h}, R), s);  // back panel (+y)
    for (int k = 0; k <= shelves; ++k) {
      const double z = k * (h - b) / shelves + b / 2;
      p.add(make_box(pos + R * Vector3d(0, 0, z), {w - 2 * b, d, b}, R), s);
      if (k == shelves) break;
      // Items: boxes of random size standing on this board.
      const double gap = (h - b) / shelves - b;
      double x = -w / 2 + b + 0.02;
      while (x < w / 2 - b - 0.08) {
        const double iw = canonical_item(rng, 0.08, 0.25);
        const double ih = canonical_item(rng, 0.3, 0.9) * gap;
        const double idp = canonical_item(rng, 0.5, 0.9) * d;
        if (x + iw > w / 2 - b - 0.01) break;
        if (rng.uniform() < fill) {
          Surface is = s;
          if (item_apps) {
            const ConfigNode& pick = item_apps->is_sequence() && !item_apps->items().empty()
                                         ? item_apps->items()[rng.below(item_apps->items().size())]
                                         : *item_apps;
            is.appearance = appearance(pick, rng);
            is.material.reset();
          } else {
            is.appearance = {Pattern::Poster, {200, 200, 200}, 0.4, 0};
          }
          p.add(make_box(pos + R * Vector3d(x + iw / 2, -d / 2 + idp / 2 + 0.01, z + b / 2 + ih / 2), {iw, idp, ih}, R), is);
        }
        x += iw + 0.015;
      }
    }
  }
  /// Uniform draw; shelf contents are random even in the canonical layout (a fixed stream).
  static double canonical_item(Rng& rng, double lo, double hi) { return rng.uniform(lo, hi); }

  void build_ladder(Parts& p, Vector3d pos, double yaw, double height, double width, double spacing,
                    double rung_r, double lean, const Surface& s) {
    // Local frame: rails along local z, rungs along local x; lean tilts about local x.
    const Eigen::Matrix3d R = rot_z(yaw) * Eigen::AngleAxisd(lean, Vector3d::UnitX()).toRotationMatrix();
    const double rail_w = 0.06, rail_d = 0.03;
    for (int sx : {-1, 1})
      p.add(make_box(pos + R * Vector3d(sx * width / 2, 0, height / 2), {rail_w, rail_d, height}, R), s);
    for (double z = spacing; z < height - 0.05; z += spacing)
      p.add(make_cylinder(pos + R * Vector3d(-width / 2, 0, z), pos + R * Vector3d(width / 2, 0, z), rung_r), s);
  }
  void build_railing(Parts& p, Vector3d a, Vector3d b, double height, double spacing, double post_r,
                     double rail_r, bool mid, const Surface& s) {
    const double len = (b - a).norm();
    const int n_posts = std::max(2, static_cast<int>(std::ceil(len / spacing)) + 1);
    for (int i = 0; i < n_posts; ++i) {
      const Vector3d f = a + (b - a) * (static_cast<double>(i) / (n_posts - 1));
      p.add(make_cylinder(f, f + Vector3d(0, 0, height), post_r), s);
    }
    const Vector3d up(0, 0, height);
    p.add(make_cylinder(a + up, b + up, rail_r), s);
    if (mid) p.add(make_cylinder(a + up * 0.5, b + up * 0.5, rail_r), s);
  }

  void parse_object(const ConfigNode& n, Scene& scene, int index) {
    if (!n.is_map()) fail(n, std::string("an object must be a mapping with a 'type', got ") + n.kind_name());
    const std::string type = str(need(n, "type"));
    static const std::vector<std::string> kCommon = {"type", "appearance", "color", "material", "jitter", "probability", "label"};
    static const std::map<std::string, std::vector<std::string>> kKeys = {
        {"box", {"center", "size", "rpy", "yaw"}},
        {"cylinder", {"base", "height", "from", "to", "radius"}},
        {"bar", {"from", "to", "radius", "profile"}},
        {"pole", {"position", "height", "radius"}},
        {"table", {"position", "yaw", "size", "top_thickness", "leg", "leg_appearance", "leg_material"}},
        {"chair", {"position", "yaw", "seat_height", "width", "back_height", "frame_appearance", "frame_material"}},
        {"shelf", {"position", "yaw", "size", "shelves", "fill", "item_appearances"}},
        {"ladder", {"position", "yaw", "height", "width", "rung_spacing", "rung_radius", "lean"}},
        {"railing", {"from", "to", "height", "post_spacing", "post_radius", "rail_radius", "mid_rail"}},
        {"poster", {"center", "size", "facing", "thickness"}},
        {"mesh", {"file", "position", "rpy", "scale", "solid", "shell_half_thickness"}},
    };
    auto it = kKeys.find(type);
    if (it == kKeys.end()) {
      std::vector<std::string> names;
      for (const auto& [k, v] : kKeys) names.push_back(k);
      std::string list;
      for (const auto& k : names) list += (list.empty() ? "" : ", ") + k;
      fail(need(n, "type"), "unknown object type '" + type + "'" + did_you_mean(type, names) + " (expected one of: " + list + ")");
    }
    std::vector<std::string> allowed = kCommon;
    allowed.insert(allowed.end(), it->second.begin(), it->second.end());
    check_keys(n, allowed, "a '" + type + "' object");

    Rng rng(derive_seed(seed_, "object." + std::to_string(index)));
    if (auto* pr = n.find("probability")) {
      const double prob = number(*pr, "probability", 0.0, 1.0);
      if (!canonical_ && !(rng.uniform() < prob)) return;
    }
    const Surface def = default_surface(type);
    Surface s = surface(n, rng, def);
    jitter_color(s.appearance, rng);
    const std::string label = n.find("label") ? str(*n.find("label")) : type;
    const double fz = floor_z_;
    Parts parts;
    if (type == "box") {
      Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
      if (auto* r = n.find("rpy")) R = rot_rpy(vec3(*r, "rpy") * kDeg);
      else if (auto* y = n.find("yaw")) R = rot_z(number(*y, "yaw") * kDeg);
      const Vector3d size = size3(need(n, "size"));
      parts.add(make_box(position(need(n, "center"), "center"), size, R), s);
    } else if (type == "cylinder") {
      const double r = number(need(n, "radius"), "radius", 1e-4, 1e3);
      if (n.find("from") || n.find("to")) {
        if (n.find("base") || n.find("height")) fail(n, "cylinder: give either base + height or from + to");
        parts.add(cylinder(n, r), s);
      } else {
        const Vector3d base = point(need(n, "base"), "base", fz);
        const double h = number(need(n, "height"), "height", 1e-4, 1e3);
        parts.add(make_cylinder(base, base + Vector3d(0, 0, h), r), s);
      }
    } else if (type == "bar") {
      const double r = opt_number(n, "radius", 0.015, 1e-4, 10);
      std::string profile = n.find("profile") ? str(*n.find("profile")) : "round";
      if (profile == "round") {
        parts.add(cylinder(n, r), s);
      } else if (profile == "square") {
        Object c = cylinder(n, r);
        Object b = make_box(c.T_world_object.translation(), {2 * r, 2 * r, 2 * c.half_height}, c.T_world_object.linear());
        parts.add(b, s);
      } else {
        fail(*n.find("profile"), "profile: expected round or square, got '" + profile + "'");
      }
    } else if (type == "pole") {
      const Vector3d base = point(need(n, "position"), "position", fz);
      if (!n.find("height") && !(ceiling_z_ - base.z() > 0))
        fail(n, "pole: its default height (up to the ceiling at z = " + num(ceiling_z_) +
                    " m) is not positive: it stands at or above the ceiling; give 'height'");
      const double h = opt_number(n, "height", ceiling_z_ - base.z(), 1e-3, 1e3);
      parts.add(make_cylinder(base, base + Vector3d(0, 0, h), opt_number(n, "radius", 0.05, 1e-3, 10)), s);
    } else if (type == "table") {
      const Vector3d size = n.find("size") ? size3(*n.find("size")) : Vector3d(1.2, 0.8, 0.75);
      const double top = opt_number(n, "top_thickness", 0.04, 0.005, 1.0);
      if (!(size.z() > top))
        fail(n.find("size") ? *n.find("size") : n,
             "table: the height (size z) must exceed top_thickness (" + num(top) + " m), or the legs have no length");
      Surface leg_s = surface(n, rng, s, "leg_appearance", "leg_material");
      build_table(&n, parts, point(need(n, "position"), "position", fz), opt_number(n, "yaw", 0) * kDeg, size, s,
                  leg_s, top, opt_number(n, "leg", 0.05, 0.005, 1.0));
    } else if (type == "chair") {
      Surface frame_s = surface(n, rng, {{Pattern::Paint, {60, 60, 60}, 1.0, 0}, {}}, "frame_appearance", "frame_material");
      build_chair(parts, point(need(n, "position"), "position", fz), opt_number(n, "yaw", 0) * kDeg,
                  opt_number(n, "seat_height", 0.45, 0.1, 2), opt_number(n, "width", 0.45, 0.1, 2),
                  opt_number(n, "back_height", 0.45, 0.05, 2), s, frame_s);
    } else if (type == "shelf") {
      const Vector3d size = n.find("size") ? size3(*n.find("size")) : Vector3d(1.0, 0.35, 1.8);
      const int shelves = n.find("shelves") ? integer(*n.find("shelves"), "shelves", 1, 20) : 4;
      if (!(size.x() > 0.05 && size.z() > 0.02 * (shelves + 1)))  // 2 cm side panels and boards
        fail(n, "shelf: size leaves no room for the side panels and boards (expected width > 0.05 m and "
                "height > 0.02 m x (shelves + 1))");
      Rng items(derive_seed(seed_, "shelf_items." + std::to_string(index)));
      build_shelf(parts, point(need(n, "position"), "position", fz), opt_number(n, "yaw", 0) * kDeg, size,
                  shelves, opt_number(n, "fill", 0.6, 0, 1), s, n.find("item_appearances"), items);
    } else if (type == "ladder") {
      build_ladder(parts, point(need(n, "position"), "position", fz), opt_number(n, "yaw", 0) * kDeg,
                   opt_number(n, "height", 3.0, 0.2, 100), opt_number(n, "width", 0.5, 0.1, 5),
                   opt_number(n, "rung_spacing", 0.3, 0.05, 5), opt_number(n, "rung_radius", 0.015, 0.002, 0.2),
                   opt_number(n, "lean", 0, -45, 45) * kDeg, s);
    } else if (type == "railing") {
      const Vector3d a = point(need(n, "from"), "from", fz), b = point(need(n, "to"), "to", fz);
      if ((b - a).norm() < 1e-3) fail(n, "railing: 'from' and 'to' coincide");
      const double spacing = opt_number(n, "post_spacing", 1.2, 0.1, 100);
      if ((b - a).norm() / spacing > kMaxRailingPosts)
        fail(n, "railing: more than " + std::to_string(kMaxRailingPosts) + " posts (length / post_spacing)");
      build_railing(parts, a, b, opt_number(n, "height", 1.0, 0.1, 10), spacing,
                    opt_number(n, "post_radius", 0.025, 0.002, 1), opt_number(n, "rail_radius", 0.02, 0.002, 1),
                    n.find("mid_rail") ? boolean(*n.find("mid_rail"), "mid_rail") : true, s);
    } else if (type == "poster") {
      const auto sz = extents(need(n, "size"), "size", 2);  // [width, height]
      const std::string facing = n.find("facing") ? str(*n.find("facing")) : "+x";
      const double th = opt_number(n, "thickness", 0.01, 0.001, 1);
      Vector3d size;
      if (facing == "+x" || facing == "-x") size = {th, sz[0], sz[1]};
      else if (facing == "+y" || facing == "-y") size = {sz[0], th, sz[1]};
      else fail(*n.find("facing"), "facing: expected +x, -x, +y or -y, got '" + facing + "'");
      parts.add(make_box(position(need(n, "center"), "center"), size), s);
    } else if (type == "mesh") {
      const ConfigNode& f = need(n, "file");
      fs::path file = str(f);
      if (file.is_relative()) file = base_dir_ / file;
      const double scale = opt_number(n, "scale", 1.0, 1e-6, 1e6);
      const Eigen::Matrix3d R = n.find("rpy") ? rot_rpy(vec3(*n.find("rpy"), "rpy") * kDeg) : Eigen::Matrix3d::Identity();
      const Vector3d t = n.find("position") ? point(*n.find("position"), "position", fz) : Vector3d::Zero();
      Eigen::Affine3d T = Eigen::Affine3d::Identity();
      T.linear() = scale * R;
      T.translation() = t;
      TriangleMesh mesh;
      try {
        mesh = load_mesh(file);
        transform_mesh(mesh, T, file, "after the object's scale, rpy and position");
      } catch (const MeshError& e) {
        fail(f, e.what());
      }
      const bool closed = mesh.is_closed();
      const bool solid = n.find("solid") ? boolean(*n.find("solid"), "solid") : closed;
      if (solid && !closed) fail(*n.find("solid"), "solid: true needs a closed mesh (every edge shared by two faces); " + file.string() + " is open");
      parts.add(make_mesh(std::make_shared<TriangleMesh>(std::move(mesh)), solid,
                          opt_number(n, "shell_half_thickness", 0.01, 0.0, 10)), s);
    }
    apply_jitter(n, parts, rng);
    for (auto& [o, surf] : parts.items) add(scene, std::move(o), surf, label);
  }

  Object cylinder(const ConfigNode& n, double r) const {
    const Vector3d a = point(need(n, "from"), "from", floor_z_), b = point(need(n, "to"), "to", floor_z_);
    if ((b - a).norm() < 1e-6) fail(n, "'from' and 'to' coincide");
    return make_cylinder(a, b, r);
  }

  Surface default_surface(const std::string& type) const {
    if (type == "table" || type == "shelf") return {{Pattern::Wood, default_color(Pattern::Wood), 1.0, 0}, {}};
    if (type == "chair") return {{Pattern::Fabric, default_color(Pattern::Fabric), 1.0, 0}, {}};
    if (type == "poster") return {{Pattern::Poster, default_color(Pattern::Poster), 1.0, 0}, {}};
    if (type == "ladder" || type == "railing" || type == "pole" || type == "bar")
      return {{Pattern::Paint, {40, 200, 230}, 1.0, 0}, {}};
    if (type == "mesh") return {{Pattern::Noise, default_color(Pattern::Noise), 1.0, 0}, {}};
    return {{Pattern::Noise, default_color(Pattern::Noise), 1.0, 0}, {}};
  }

  void apply_jitter(const ConfigNode& n, Parts& parts, Rng& rng) const {
    const ConfigNode* j = n.find("jitter");
    if (!j) return;
    check_keys(*j, {"position", "yaw"}, "'jitter'");
    Vector3d dp = Vector3d::Zero();
    double dyaw = 0;
    if (auto* p = j->find("position")) {
      if (p->is_scalar()) dp = Vector3d(1, 1, 0) * number(*p, "position", 0, 100);
      else dp = position(*p, "position");
    }
    if (auto* y = j->find("yaw")) dyaw = number(*y, "yaw", 0, 360) * kDeg;
    if (canonical_ || parts.items.empty()) return;
    const Vector3d off(rng.uniform(-1, 1) * dp.x(), rng.uniform(-1, 1) * dp.y(), rng.uniform(-1, 1) * dp.z());
    const double yaw = rng.uniform(-1, 1) * dyaw;
    Eigen::AlignedBox3d box;
    for (const auto& [o, s] : parts.items) box.extend(o.bounds());
    const Vector3d anchor(box.center().x(), box.center().y(), 0);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translate(anchor + off * position_jitter_scale_).rotate(rot_z(yaw)).translate(-anchor);
    for (auto& [o, s] : parts.items) {
      if (o.kind == ShapeKind::Mesh) {
        auto m = std::make_shared<TriangleMesh>(*o.mesh);
        for (auto& v : m->vertices) v = (T * v.cast<double>()).cast<float>();
        o.mesh = m;
      } else {
        o.T_world_object = T * o.T_world_object;
      }
    }
  }

  void parse_clutter(const ConfigNode& n, Scene& scene, int index) {
    check_keys(n, {"region", "count", "types", "size", "appearances", "clearance"}, "a clutter block");
    const ConfigNode& region = need(n, "region");
    check_keys(region, {"min", "max"}, "a clutter region");
    const Vector3d lo = point(need(region, "min"), "min", floor_z_), hi = point(need(region, "max"), "max", floor_z_);
    if (!(hi.x() > lo.x() && hi.y() > lo.y())) fail(region, "clutter region: max must exceed min in x and y");
    Rng rng(derive_seed(seed_, "clutter." + std::to_string(index)));
    int count = 5;
    if (auto* c = n.find("count")) {
      if (c->is_sequence()) {
        if (c->items().size() != 2) fail(*c, "count: expected n or [min, max] with 0 <= min <= max");
        const int lo_n = integer(c->items()[0], "count", 0, kMaxClutterCount);
        const int hi_n = integer(c->items()[1], "count", 0, kMaxClutterCount);
        if (hi_n < lo_n) fail(*c, "count: expected n or [min, max] with 0 <= min <= max");
        count = lo_n + static_cast<int>(rng.below(static_cast<std::uint64_t>(hi_n - lo_n + 1)));
      } else {
        count = integer(*c, "count", 0, kMaxClutterCount);
      }
    }
    std::vector<std::string> types = {"box", "cylinder"};
    if (auto* t = n.find("types")) {
      types.clear();
      for (const auto& i : seq(*t, "types")) {
        const std::string name = str(i);
        static const std::vector<std::string> kTypes = {"box", "cylinder", "bar", "chair", "table", "shelf"};
        if (std::find(kTypes.begin(), kTypes.end(), name) == kTypes.end())
          fail(i, "unknown clutter type '" + name + "'" + did_you_mean(name, kTypes) +
                      " (expected box, cylinder, bar, chair, table or shelf)");
        types.push_back(name);
      }
      if (types.empty()) fail(*t, "types: the list is empty");
    }
    double smin = 0.2, smax = 0.6;
    if (auto* s = n.find("size")) {
      const auto v = numbers(*s, "size");
      if (v.size() != 2 || v[0] <= 0 || v[1] < v[0] || v[1] > kMaxObjectSize)
        fail(*s, "size: expected [min, max] with 0 < min <= max <= " + num(kMaxObjectSize) + " (m)");
      smin = v[0];
      smax = v[1];
    }
    const double clearance = opt_number(n, "clearance", 0.1, 0, 10);
    const ConfigNode* apps = n.find("appearances");
    std::vector<Eigen::AlignedBox3d> occupied;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
      const auto& lbl = scene.objects[i].label;
      if (lbl != "floor" && lbl != "ceiling") occupied.push_back(scene.objects[i].bounds());
    }
    for (const auto& k : keep_out_) occupied.push_back(k);
    for (int c = 0; c < count; ++c) {
      for (int attempt = 0; attempt < 50; ++attempt) {
        const std::string& type = types[rng.below(types.size())];
        const Vector3d pos(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()), lo.z());
        const double yaw = rng.uniform(0, 2 * 3.14159265358979);
        const double size = rng.uniform(smin, smax);
        Surface s = default_surface(type == "box" || type == "cylinder" ? "clutter" : type);
        if (apps) {
          const ConfigNode& pick = apps->is_sequence() && !apps->items().empty()
                                       ? apps->items()[rng.below(apps->items().size())]
                                       : *apps;
          s.appearance = appearance(pick, rng);
        } else {
          static const Pattern kPats[] = {Pattern::Noise, Pattern::Wood, Pattern::Poster, Pattern::Fabric, Pattern::Paint};
          s.appearance.pattern = kPats[rng.below(5)];
          s.appearance.color = {static_cast<std::uint8_t>(rng.uniform(40, 230)),
                                static_cast<std::uint8_t>(rng.uniform(40, 230)),
                                static_cast<std::uint8_t>(rng.uniform(40, 230))};
        }
        if (rng.bernoulli(0.1)) s.material = Material::IrAbsorbing, s.appearance.color = {25, 25, 25};
        Parts parts;
        if (type == "box") {
          const Vector3d sz(size, size * rng.uniform(0.5, 1.5), size * rng.uniform(0.5, 2.0));
          parts.add(make_box(pos + Vector3d(0, 0, sz.z() / 2), sz, rot_z(yaw)), s);
        } else if (type == "cylinder") {
          parts.add(make_cylinder(pos, pos + Vector3d(0, 0, size * rng.uniform(1.0, 3.0)), size / 2), s);
        } else if (type == "bar") {
          const Vector3d top = pos + Vector3d(0, 0, rng.uniform(1.0, std::max(1.1, ceiling_z_ - floor_z_)));
          parts.add(make_cylinder(pos, top, rng.uniform(0.01, 0.03)), s);
        } else if (type == "chair") {
          build_chair(parts, pos, yaw, 0.45, 0.45, 0.45, s, {{Pattern::Paint, {60, 60, 60}, 1.0, 0}, {}});
        } else if (type == "table") {
          build_table(nullptr, parts, pos, yaw, {rng.uniform(0.8, 1.6), rng.uniform(0.6, 1.0), 0.75}, s, s);
        } else if (type == "shelf") {
          build_shelf(parts, pos, yaw, {rng.uniform(0.6, 1.2), 0.35, rng.uniform(1.2, 2.0)}, 4, 0.5, s, nullptr, rng);
        }
        Eigen::AlignedBox3d box;
        for (const auto& [o, ps] : parts.items) box.extend(o.bounds());
        if (have_shell_ && ((box.min().head<2>().array() < shell_lo_.head<2>().array()).any() ||
                            (box.max().head<2>().array() > shell_hi_.head<2>().array()).any()))
          continue;
        if (!region_contains(lo, hi, box)) continue;
        Eigen::AlignedBox3d grown = box;
        grown.min().head<2>().array() -= clearance;
        grown.max().head<2>().array() += clearance;
        grown.min().z() += 0.01;  // standing on the floor is not a collision
        if (std::any_of(occupied.begin(), occupied.end(), [&](const auto& b) { return boxes_overlap(b, grown); }))
          continue;
        occupied.push_back(box);
        for (auto& [o, ps] : parts.items) add(scene, std::move(o), ps, "clutter_" + type);
        break;
      }
    }
  }
  static bool region_contains(const Vector3d& lo, const Vector3d& hi, const Eigen::AlignedBox3d& b) {
    return b.min().x() >= lo.x() && b.min().y() >= lo.y() && b.max().x() <= hi.x() && b.max().y() <= hi.y();
  }

  void add_default_lights(Scene& scene) const {
    Eigen::AlignedBox3d b;
    for (const auto& o : scene.objects) b.extend(o.bounds());
    const double z = have_shell_ ? ceiling_z_ - 0.3 : b.max().z() + 0.5;
    const Vector3d lo = have_shell_ ? shell_lo_ : b.min(), hi = have_shell_ ? shell_hi_ : b.max();
    const int nx = std::clamp(static_cast<int>(std::round((hi.x() - lo.x()) / 5.0)), 1, 6);
    const int ny = std::clamp(static_cast<int>(std::round((hi.y() - lo.y()) / 5.0)), 1, 6);
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < ny; ++j) {
        PointLight l;
        l.position = {lo.x() + (i + 0.5) * (hi.x() - lo.x()) / nx, lo.y() + (j + 0.5) * (hi.y() - lo.y()) / ny, z};
        l.intensity = 0.75;
        scene.lights.push_back(l);
      }
  }

  std::string source_;
  std::uint64_t seed_;
  bool canonical_;
  fs::path base_dir_;
  std::map<std::string, const ConfigNode*> palette_;
  std::vector<Eigen::AlignedBox3d> keep_out_;
  double floor_z_ = 0.0, ceiling_z_ = 3.0;
  bool have_shell_ = false;
  Vector3d shell_lo_ = Vector3d::Zero(), shell_hi_ = Vector3d::Zero();
  int wall_index_ = 0;
  double position_jitter_scale_ = 1.0, color_jitter_ = 0.15, light_intensity_jitter_ = 0.25,
         light_position_jitter_ = 0.5, ambient_jitter_ = 0.08;
};

std::string lower_ext(const fs::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

}  // namespace

std::vector<std::string> builtin_layout_names() {
  std::vector<std::string> out;
  for (const auto& [name, text] : detail::builtin_layout_table()) out.emplace_back(name);
  return out;
}

std::string builtin_layout_text(std::string_view name) {
  for (const auto& [n, text] : detail::builtin_layout_table())
    if (n == name) return std::string(text);
  std::string list;
  for (const auto& n : builtin_layout_names()) list += (list.empty() ? "" : ", ") + n;
  throw LayoutError("unknown built-in layout '" + std::string(name) + "'" +
                    did_you_mean(std::string(name), builtin_layout_names()) + " (built-in: " + list + ")");
}

Scene parse_layout(const std::string& yaml_text, const std::string& source, std::uint64_t seed,
                   const fs::path& base_dir) {
  try {
    return LayoutParser(source, seed, base_dir).parse(yaml_text);
  } catch (const InputError& e) {  // the shared checks; callers expect LayoutError
    throw LayoutError(e.what());
  }
}

Scene load_layout_file(const fs::path& file, std::uint64_t seed) {
  std::error_code ec;
  if (fs::is_directory(file, ec)) throw LayoutError(file.string() + ": is a directory (expected a layout file)");
  std::ifstream in(file);
  if (!in) throw LayoutError(file.string() + ": cannot open the layout file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_layout(ss.str(), file.string(), seed, file.parent_path());
}

Scene mesh_world(const fs::path& file, std::uint64_t seed, const MeshWorldOptions& options) {
  TriangleMesh mesh = load_mesh(file);
  if (options.scale != 1.0) {
    std::ostringstream what;
    what << "after mesh_scale " << options.scale;
    transform_mesh(mesh, Eigen::Affine3d(Eigen::Scaling(options.scale)), file, what.str());
  }
  const bool closed = mesh.is_closed();
  Scene scene;
  scene.name = file.stem().string();
  Object o = make_mesh(std::make_shared<TriangleMesh>(std::move(mesh)), closed, options.shell_half_thickness);
  Rng rng(derive_seed(seed, "mesh_world"));
  o.appearance.seed = static_cast<std::uint32_t>(rng.next_u64());
  if (seed != 0) {
    static const Pattern kPats[] = {Pattern::Noise, Pattern::Tiles, Pattern::Wood, Pattern::Poster};
    o.appearance.pattern = kPats[rng.below(4)];
  }
  o.label = "mesh";
  const Eigen::AlignedBox3d b = o.bounds();
  scene.objects.push_back(std::move(o));
  const Eigen::Vector3d c = b.center();
  const double z = b.max().z() - 0.25 * (b.max().z() - b.min().z());
  for (double fx : {-0.25, 0.25}) {
    PointLight l;
    l.position = {c.x() + fx * b.sizes().x(), c.y(), z};
    l.intensity = 0.7;
    l.falloff = std::max(3.0, 0.5 * b.sizes().norm());
    scene.lights.push_back(l);
  }
  scene.ambient = 0.4;
  return scene;
}

Scene load_world_scene(const std::string& spec, std::uint64_t seed) {
  if (spec.empty()) throw LayoutError("empty world layout (expected a built-in name or a file)");
  const auto names = builtin_layout_names();
  if (std::find(names.begin(), names.end(), spec) != names.end())
    return parse_layout(builtin_layout_text(spec), "<built-in " + spec + ">", seed);
  const fs::path p(spec);
  const std::string ext = lower_ext(p);
  if (ext == ".obj" || ext == ".ply") return mesh_world(p, seed);
  if (ext == ".yaml" || ext == ".yml") {
    if (!fs::exists(p)) throw LayoutError(spec + ": layout file does not exist");
    return load_layout_file(p, seed);
  }
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  throw LayoutError("unknown world '" + spec + "'" + did_you_mean(spec, names) + ": expected a built-in layout (" +
                    list + "), a .yaml/.yml layout file or a .obj/.ply mesh");
}

}  // namespace augplan::sim
