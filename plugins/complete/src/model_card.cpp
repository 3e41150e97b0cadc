#include "augplan/complete/model_card.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <sstream>

#include "augplan/yaml_reader.hpp"

namespace augplan::complete {

namespace fs = std::filesystem;

CardError::CardError(const fs::path& card, const std::string& key, const std::string& problem)
    : std::runtime_error("card '" + card.string() + "': " + (key.empty() ? "" : key + ": ") + problem), key_(key) {}

const char* to_string(ChannelSource s) {
  switch (s) {
    case ChannelSource::Red: return "red";
    case ChannelSource::Green: return "green";
    case ChannelSource::Blue: return "blue";
    case ChannelSource::Grey: return "grey";
    case ChannelSource::SparseDepth: return "sparse_depth";
    case ChannelSource::ValidMask: return "valid_mask";
    case ChannelSource::PriorNearest: return "prior_nearest";
  }
  return "?";
}

bool ModelCard::has_colour_channels() const {
  return std::any_of(channels.begin(), channels.end(), [](const ChannelSpec& s) {
    return s.source == ChannelSource::Red || s.source == ChannelSource::Green || s.source == ChannelSource::Blue ||
           s.source == ChannelSource::Grey;
  });
}

fs::path default_card_path(const fs::path& model) {
  fs::path c = model;
  c.replace_extension(".yaml");
  return c;
}

namespace {

constexpr ChannelSource kSources[] = {ChannelSource::Red,        ChannelSource::Green,     ChannelSource::Blue,
                                      ChannelSource::Grey,       ChannelSource::SparseDepth, ChannelSource::ValidMask,
                                      ChannelSource::PriorNearest};
const char* kSourceList = "red, green, blue, grey, sparse_depth, valid_mask, prior_nearest";
// Bound on channel gains (scale / std), offsets (mean / std) and z_max: far inside float range.
constexpr double kMaxGain = 1e6;

std::string num(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

struct Reader {
  fs::path card;
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    throw CardError(card, key, problem);
  }
  void only_keys(const ConfigNode& n, const std::string& where, const std::vector<std::string>& keys) const {
    if (const ConfigNode::Entry* e = yaml::find_unknown_key(n, keys)) {
      std::string list;
      for (const auto& a : keys) list += (list.empty() ? "" : ", ") + a;
      fail(where.empty() ? e->key : where + "." + e->key, "unknown key (expected one of " + list + ")");
    }
  }
  const ConfigNode* map(const ConfigNode& parent, const char* key, const std::string& where, bool required) const {
    const ConfigNode* n = parent.find(key);
    if (!n) {
      if (required) fail(where, "missing (expected a mapping)");
      return nullptr;
    }
    if (!n->is_map()) fail(where, "expected a mapping");
    return n;
  }
  double real(const ConfigNode& parent, const char* key, const std::string& where, std::optional<double> def) const {
    const ConfigNode* n = parent.find(key);
    if (!n) {
      if (!def) fail(where, "missing (expected a number)");
      return *def;
    }
    const std::optional<double> v = yaml::number_value(*n);  // .nan / .inf read, refused below
    if (!v) fail(where, "expected a number, got " + yaml::describe(*n));
    if (!std::isfinite(*v)) fail(where, "expected a finite number");
    return *v;
  }
  int integer(const ConfigNode& parent, const char* key, const std::string& where, std::optional<int> def) const {
    const ConfigNode* n = parent.find(key);
    if (!n) {
      if (!def) fail(where, "missing (expected an integer)");
      return *def;
    }
    const std::optional<std::int64_t> v = yaml::integer_value(*n);
    if (!v || *v < std::numeric_limits<int>::min() || *v > std::numeric_limits<int>::max())
      fail(where, "expected an integer, got " + yaml::describe(*n));
    return static_cast<int>(*v);
  }
  bool boolean(const ConfigNode& parent, const char* key, const std::string& where, bool def) const {
    const ConfigNode* n = parent.find(key);
    if (!n) return def;
    const std::optional<bool> v = n->is_scalar() ? yaml::bool_value(*n) : std::nullopt;
    if (!v) fail(where, "expected true or false, got " + yaml::describe(*n));
    return *v;
  }
  // A non-empty list of finite numbers, each > 0.
  std::vector<double> positive_list(const ConfigNode& parent, const char* key, const std::string& where,
                                    const char* unit) const {
    const ConfigNode* n = parent.find(key);
    if (!n) fail(where, "missing (expected a non-empty list of numbers)");
    if (!n->is_sequence() || n->items().empty())
      fail(where, "expected a non-empty list of numbers, got " + yaml::describe(*n));
    std::vector<double> out;
    for (std::size_t i = 0; i < n->items().size(); ++i) {
      const std::string w = where + "[" + std::to_string(i) + "]";
      const std::optional<double> v = yaml::number_value(n->items()[i]);
      if (!v) fail(w, "expected a number, got " + yaml::describe(n->items()[i]));
      if (!std::isfinite(*v)) fail(w, "expected a finite number");
      if (!(*v > 0)) fail(w, std::string("must be > 0") + unit + ", got " + num(*v));
      out.push_back(*v);
    }
    return out;
  }
  std::string text(const ConfigNode& parent, const char* key, const std::string& where, std::optional<std::string> def) const {
    const ConfigNode* n = parent.find(key);
    if (!n) {
      if (!def) fail(where, "missing (expected a string)");
      return *def;
    }
    if (!n->is_scalar()) fail(where, "expected a string");
    return n->text();
  }
};

}  // namespace

ModelCard load_model_card(const fs::path& card_path, const fs::path& model_override) {
  Reader rd{card_path};
  ModelCard c;
  c.card_path = card_path;
  std::error_code ec;
  if (!fs::exists(card_path, ec)) rd.fail("", "file not found (every model needs a card next to it, see docs/depth-completion.md)");
  if (fs::is_directory(card_path, ec)) rd.fail("", "is a folder, expected a YAML model card");
  ConfigNode root;
  try {
    root = load_yaml_file(card_path);  // rejects duplicate keys and alias cycles, with line and column
  } catch (const ConfigError& e) {
    const Diagnostic& d = e.diagnostics().front();
    std::string what = d.message;
    if (what.rfind("malformed YAML: ", 0) == 0) what = "not valid YAML: " + what.substr(16);
    if (d.where.line > 0) what = "line " + std::to_string(d.where.line) + ", column " + std::to_string(d.where.column) + ": " + what;
    rd.fail(d.key, what);
  }
  if (!root.is_map()) rd.fail("", "expected a mapping at the top level");
  rd.only_keys(root, "", {"format", "description", "model", "z_max", "input", "output", "calibration"});
  const std::string format = rd.text(root, "format", "format", std::nullopt);
  if (format != "augplan.depth_completion/1")
    rd.fail("format", "unsupported format '" + format + "' (expected 'augplan.depth_completion/1')");

  if (!model_override.empty()) {
    c.model_path = model_override;
  } else {
    const std::string m = rd.text(root, "model", "model", card_path.stem().string() + ".onnx");
    c.model_path = fs::path(m).is_absolute() ? fs::path(m) : card_path.parent_path() / m;
  }
  c.model_path = c.model_path.lexically_normal();

  c.z_max = rd.real(root, "z_max", "z_max", std::nullopt);
  if (!(c.z_max > 0)) rd.fail("z_max", "must be > 0 (metres)");
  if (c.z_max > kMaxGain) rd.fail("z_max", "must be at most " + num(kMaxGain) + " m, got " + num(c.z_max));

  const ConfigNode& in = *rd.map(root, "input", "input", true);
  rd.only_keys(in, "input", {"name", "width", "height", "multiple_of", "downscale", "on_size_mismatch", "colour_free",
                           "channels"});
  c.input_name = rd.text(in, "name", "input.name", std::string());
  c.multiple_of = rd.integer(in, "multiple_of", "input.multiple_of", 16);
  if (c.multiple_of < 1) rd.fail("input.multiple_of", "must be >= 1");
  c.downscale = rd.integer(in, "downscale", "input.downscale", 1);
  if (c.downscale < 1 || c.downscale > 4) rd.fail("input.downscale", "must be in [1, 4], got " + std::to_string(c.downscale));
  c.width = rd.integer(in, "width", "input.width", std::nullopt);
  c.height = rd.integer(in, "height", "input.height", std::nullopt);
  for (auto [v, key] : {std::pair{c.width, "input.width"}, std::pair{c.height, "input.height"}}) {
    if (v < 1 || v > 8192) rd.fail(key, "must be in [1, 8192], got " + std::to_string(v));
    if (v % c.multiple_of != 0)
      rd.fail(key, std::to_string(v) + " is not a multiple of " + std::to_string(c.multiple_of) +
                       " (input.multiple_of)");
  }
  const std::string mismatch = rd.text(in, "on_size_mismatch", "input.on_size_mismatch", "resize");
  if (mismatch != "resize" && mismatch != "reject")
    rd.fail("input.on_size_mismatch", "must be 'resize' or 'reject', got '" + mismatch + "'");
  c.resize_on_mismatch = mismatch == "resize";
  c.colour_free = rd.boolean(in, "colour_free", "input.colour_free", false);

  const ConfigNode* ch = in.find("channels");
  if (!ch || !ch->is_sequence() || ch->items().empty())
    rd.fail("input.channels", "missing or empty (expected a list of channels)");
  for (std::size_t i = 0; i < ch->items().size(); ++i) {
    const std::string where = "input.channels[" + std::to_string(i) + "]";
    const ConfigNode& n = ch->items()[i];
    if (!n.is_map()) rd.fail(where, "expected a mapping {source: ..., scale: ..., mean: ..., std: ...}");
    rd.only_keys(n, where, {"source", "scale", "mean", "std"});
    const std::string src = rd.text(n, "source", where + ".source", std::nullopt);
    ChannelSpec s;
    bool found = false;
    for (ChannelSource cs : kSources)
      if (src == to_string(cs)) {
        s.source = cs;
        found = true;
      }
    if (!found) rd.fail(where + ".source", "unknown source '" + src + "' (expected one of " + kSourceList + ")");
    const bool colour = s.source == ChannelSource::Red || s.source == ChannelSource::Green ||
                        s.source == ChannelSource::Blue || s.source == ChannelSource::Grey;
    const bool depth = s.source == ChannelSource::SparseDepth || s.source == ChannelSource::PriorNearest;
    s.scale = rd.real(n, "scale", where + ".scale", colour ? 1.0 / 255.0 : depth ? 1.0 / c.z_max : 1.0);
    s.mean = rd.real(n, "mean", where + ".mean", 0.0);
    s.std = rd.real(n, "std", where + ".std", 1.0);
    if (s.std == 0.0) rd.fail(where + ".std", "must not be 0");
    if (!(s.std > 0)) rd.fail(where + ".std", "must be > 0, got " + num(s.std));
    // The network runs on value = raw * (scale / std) - mean / std in float; a tiny std or a
    // huge scale or mean overflows that to inf (or to values no model was trained on).
    const double gain = s.scale / s.std, offset = s.mean / s.std;
    if (!(std::abs(gain) <= kMaxGain))
      rd.fail(where + (std::abs(s.scale) > kMaxGain ? ".scale" : ".std"),
              "scale / std = " + num(gain) + " (scale " + num(s.scale) + ", std " + num(s.std) +
                  "), expected at most " + num(kMaxGain) + " in magnitude");
    if (!(std::abs(offset) <= kMaxGain))
      rd.fail(where + (std::abs(s.mean) > kMaxGain ? ".mean" : ".std"),
              "mean / std = " + num(offset) + " (mean " + num(s.mean) + ", std " + num(s.std) +
                  "), expected at most " + num(kMaxGain) + " in magnitude");
    c.channels.push_back(s);
  }

  const ConfigNode& out = *rd.map(root, "output", "output", true);
  rd.only_keys(out, "output", {"depth", "laplace_scale"});
  const ConfigNode& d = *rd.map(out, "depth", "output.depth", true);
  rd.only_keys(d, "output.depth", {"name", "mode"});
  c.depth_output = rd.text(d, "name", "output.depth.name", std::string());
  const std::string mode = rd.text(d, "mode", "output.depth.mode", "absolute");
  if (mode == "absolute") c.depth_mode = DepthOutputMode::Absolute;
  else if (mode == "residual") c.depth_mode = DepthOutputMode::Residual;
  else rd.fail("output.depth.mode", "must be 'absolute' or 'residual', got '" + mode + "'");
  if (c.depth_mode == DepthOutputMode::Residual &&
      std::none_of(c.channels.begin(), c.channels.end(), [](const ChannelSpec& s) { return s.source == ChannelSource::PriorNearest; }))
    rd.fail("output.depth.mode", "'residual' needs a prior_nearest input channel (the residual is added to it)");
  if (const ConfigNode* b = out.find("laplace_scale")) {
    if (!b->is_map()) rd.fail("output.laplace_scale", "expected a mapping {name: ..., min: ...}");
    rd.only_keys(*b, "output.laplace_scale", {"name", "min"});
    c.has_laplace_scale = true;
    c.scale_output = rd.text(*b, "name", "output.laplace_scale.name", std::string());
    c.min_scale = rd.real(*b, "min", "output.laplace_scale.min", 1e-3);
    if (!(c.min_scale > 0)) rd.fail("output.laplace_scale.min", "must be > 0 (metres)");
  }
  if (c.has_laplace_scale && c.depth_output.empty() != c.scale_output.empty())
    rd.fail("output", "name both outputs or neither");

  if (const ConfigNode* cal = root.find("calibration")) {
    if (!cal->is_map()) rd.fail("calibration", "expected a mapping {fitted_on: ..., b: [...], scale: [...]}");
    rd.only_keys(*cal, "calibration", {"fitted_on", "b", "scale"});
    if (!c.has_laplace_scale) rd.fail("calibration", "the card has no output.laplace_scale to calibrate");
    ScaleCalibration k;
    k.fitted_on = rd.text(*cal, "fitted_on", "calibration.fitted_on", std::nullopt);
    k.b = rd.positive_list(*cal, "b", "calibration.b", " (m)");
    k.scale = rd.positive_list(*cal, "scale", "calibration.scale", "");
    for (std::size_t i = 1; i < k.b.size(); ++i)
      if (!(k.b[i] > k.b[i - 1]))
        rd.fail("calibration.b[" + std::to_string(i) + "]",
                "must be greater than b[" + std::to_string(i - 1) + "] = " + num(k.b[i - 1]) +
                    " (strictly increasing), got " + num(k.b[i]));
    if (k.scale.size() != k.b.size())
      rd.fail("calibration.scale", "has " + std::to_string(k.scale.size()) + " entries, calibration.b has " +
                                       std::to_string(k.b.size()) + "; expected one factor per centre");
    c.calibration = std::move(k);
  }
  return c;
}

}  // namespace augplan::complete
