#include "augplan/runtime/graph.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <regex>
#include <set>
#include <sstream>

#include "augplan/runtime/pipeline_loader.hpp"

namespace augplan {
namespace fs = std::filesystem;

int Graph::node_index(const std::string& name) const {
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].name == name) return static_cast<int>(i);
  return -1;
}

namespace {

const std::vector<std::string> kStageKeys = {"type", "params", "inputs", "rate"};
const std::vector<std::string> kClockKeys = {"dt", "duration", "max_ticks"};
// duration / dt beyond this is a typo (dt: 1e-300), and past 2^63 it cannot even be counted.
constexpr double kMaxClockTicks = 1e9;

struct Errors {
  std::vector<Diagnostic> list;
  void add(const Location& l, const std::string& stage, const std::string& key,
           const std::string& msg) {
    list.push_back({l, stage, key, msg});
  }
  void add(const ConfigError& e) {
    list.insert(list.end(), e.diagnostics().begin(), e.diagnostics().end());
  }
};

// A value echoed in a message: at most 80 characters (not cut inside a UTF-8 sequence).
std::string shown(const std::string& text) {
  if (text.size() <= 80) return text;
  std::size_t n = 77;
  while (n > 0 && (static_cast<unsigned char>(text[n]) & 0xC0) == 0x80) --n;
  return text.substr(0, n) + "...";
}

std::string describe(const ConfigNode& n) {
  if (n.is_scalar()) return (n.quoted() ? "the string \"" : "'") + shown(n.text()) + (n.quoted() ? "\"" : "'");
  return n.kind_name();
}

[[noreturn]] void fail(const ConfigNode& n, const std::string& stage, const std::string& key,
                       const std::string& msg) {
  throw ConfigError(Diagnostic{n.location(), stage, key, msg});
}

std::optional<double> parse_double(const std::string& t) {
  if (t == ".inf" || t == ".Inf" || t == "+.inf" || t == "inf") return std::numeric_limits<double>::infinity();
  if (t == "-.inf" || t == "-.Inf" || t == "-inf") return -std::numeric_limits<double>::infinity();
  if (t.empty()) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(t.c_str(), &end);
  if (end != t.c_str() + t.size() || errno == ERANGE || std::isnan(v)) return std::nullopt;
  return v;
}

std::optional<std::int64_t> parse_int(const std::string& t) {
  if (t.empty()) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(t.c_str(), &end, 10);
  if (end != t.c_str() + t.size() || errno == ERANGE) return std::nullopt;
  return v;
}

double as_double(const ConfigNode& n, const std::string& stage, const std::string& key) {
  if (n.is_scalar() && !n.quoted())
    if (auto v = parse_double(n.text())) return *v;
  fail(n, stage, key, "expected a number, got " + describe(n));
}

std::int64_t as_int(const ConfigNode& n, const std::string& stage, const std::string& key) {
  if (n.is_scalar() && !n.quoted())
    if (auto v = parse_int(n.text())) return *v;
  fail(n, stage, key, "expected an integer, got " + describe(n));
}

bool as_bool(const ConfigNode& n, const std::string& stage, const std::string& key) {
  if (n.is_scalar() && !n.quoted()) {
    const std::string& t = n.text();
    if (t == "true" || t == "True" || t == "TRUE") return true;
    if (t == "false" || t == "False" || t == "FALSE") return false;
  }
  fail(n, stage, key, "expected true or false, got " + describe(n));
}

std::string as_string(const ConfigNode& n, const std::string& stage, const std::string& key) {
  if (n.is_scalar()) return n.text();
  fail(n, stage, key, std::string("expected a string, got ") + n.kind_name());
}

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

void check_range(const ParamSpec& spec, double v, const ConfigNode& n, const std::string& stage,
                 const std::string& key) {
  // Infinity only where the spec's range names it (range(0, inf)): an unbounded spec means
  // "any number", and .inf positions or sizes have crashed Embree and hung loops.
  const bool inf_declared = (v > 0 && spec.max && std::isinf(*spec.max)) || (v < 0 && spec.min && std::isinf(*spec.min));
  if (std::isinf(v) && !inf_declared)
    fail(n, stage, key, "expected a finite number, got " + fmt(v));
  if ((spec.min && v < *spec.min) || (spec.max && v > *spec.max)) {
    std::string range = "[" + (spec.min ? fmt(*spec.min) : std::string("-inf")) + ", " +
                        (spec.max ? fmt(*spec.max) : std::string("inf")) + "]";
    fail(n, stage, key,
         "value " + fmt(v) + " is out of range " + range + (spec.unit.empty() ? "" : " " + spec.unit));
  }
}

void check_choice(const ParamSpec& spec, const std::string& v, const ConfigNode& n,
                  const std::string& stage, const std::string& key) {
  if (spec.choices.empty()) return;
  if (std::find(spec.choices.begin(), spec.choices.end(), v) != spec.choices.end()) return;
  std::string list;
  for (const auto& c : spec.choices) list += (list.empty() ? "" : ", ") + c;
  fail(n, stage, key, "'" + shown(v) + "' is not one of: " + list + did_you_mean(v, spec.choices));
}

const ConfigNode& as_sequence(const ConfigNode& n, const ParamSpec& spec, const std::string& stage,
                              const std::string& key) {
  if (!n.is_sequence()) fail(n, stage, key, std::string("expected a list, got ") + describe(n));
  if (spec.length && spec.type != ParamType::DoubleMatrix && n.items().size() != *spec.length)
    fail(n, stage, key,
         "expected a list of " + std::to_string(*spec.length) + " elements, got " +
             std::to_string(n.items().size()));
  return n;
}

fs::path base_dir_of(const Location& loc) {
  std::error_code ec;
  if (loc.file.empty() || loc.file == "<command line>") return fs::current_path(ec);
  return fs::absolute(fs::path(loc.file), ec).parent_path();
}

}  // namespace

ParamValue convert_param(const ParamSpec& spec, const ConfigNode& n, const fs::path& output_dir,
                         const std::string& stage) {
  const std::string key = "params." + spec.name;
  switch (spec.type) {
    case ParamType::Bool: return as_bool(n, stage, key);
    case ParamType::Int: {
      const std::int64_t v = as_int(n, stage, key);
      check_range(spec, static_cast<double>(v), n, stage, key);
      return v;
    }
    case ParamType::Double: {
      const double v = as_double(n, stage, key);
      check_range(spec, v, n, stage, key);
      return v;
    }
    case ParamType::String: {
      std::string v = as_string(n, stage, key);
      check_choice(spec, v, n, stage, key);
      return v;
    }
    case ParamType::Path: {
      const std::string v = as_string(n, stage, key);
      if (v.empty()) fail(n, stage, key, "expected a path, got an empty string");
      fs::path p(v);
      if (p.is_relative()) p = base_dir_of(n.location()) / p;
      p = p.lexically_normal();
      std::error_code ec;
      if (!fs::exists(p, ec)) fail(n, stage, key, "path does not exist: " + p.string());
      return p.string();
    }
    case ParamType::OutputPath: {
      const std::string v = as_string(n, stage, key);
      if (v.empty()) fail(n, stage, key, "expected a path, got an empty string");
      fs::path p(v);
      if (p.is_relative()) p = output_dir / p;
      return p.lexically_normal().string();
    }
    case ParamType::DoubleList: {
      std::vector<double> out;
      for (const auto& i : as_sequence(n, spec, stage, key).items()) {
        out.push_back(as_double(i, stage, key));
        check_range(spec, out.back(), i, stage, key);
      }
      return out;
    }
    case ParamType::IntList: {
      std::vector<std::int64_t> out;
      for (const auto& i : as_sequence(n, spec, stage, key).items()) {
        out.push_back(as_int(i, stage, key));
        check_range(spec, static_cast<double>(out.back()), i, stage, key);
      }
      return out;
    }
    case ParamType::StringList: {
      std::vector<std::string> out;
      for (const auto& i : as_sequence(n, spec, stage, key).items()) {
        out.push_back(as_string(i, stage, key));
        check_choice(spec, out.back(), i, stage, key);
      }
      return out;
    }
    case ParamType::DoubleMatrix: {
      DoubleMatrix out;
      for (const auto& row : as_sequence(n, spec, stage, key).items()) {
        if (!row.is_sequence()) fail(row, stage, key, "expected a list of numbers, got " + describe(row));
        if (spec.length && row.items().size() != *spec.length)
          fail(row, stage, key,
               "expected rows of " + std::to_string(*spec.length) + " numbers, got " +
                   std::to_string(row.items().size()));
        std::vector<double> r;
        for (const auto& i : row.items()) {
          r.push_back(as_double(i, stage, key));
          check_range(spec, r.back(), i, stage, key);
        }
        out.push_back(std::move(r));
      }
      return out;
    }
  }
  fail(n, stage, key, "unsupported parameter type");
}

namespace {

struct PendingInput {
  std::string port;
  std::string source_stage;
  std::string source_port;
  bool back_edge = false;
  Location where;
  std::string text;
};

struct PendingNode {
  std::string name;
  const ConfigNode* node = nullptr;
  const StageSpec* spec = nullptr;
  std::vector<PendingInput> inputs;
  std::optional<double> rate;
};

bool parse_reference(const std::string& raw, std::string& stage, std::string& port, bool& back) {
  static const std::regex re("([A-Za-z_][A-Za-z0-9_]*)\\.([A-Za-z_][A-Za-z0-9_]*)(~?)");
  std::smatch m;
  if (!std::regex_match(raw, m, re)) return false;
  stage = m[1];
  port = m[2];
  back = m[3].length() > 0;
  return true;
}

void check_known_keys(const ConfigNode& map, const std::vector<std::string>& allowed,
                      const std::string& stage, const std::string& prefix, const std::string& what,
                      Errors& errors) {
  for (const auto& e : map.entries()) {
    if (std::find(allowed.begin(), allowed.end(), e.key) == allowed.end())
      errors.add(e.key_location, stage, prefix + e.key,
                 "unknown " + what + " '" + e.key + "'" + did_you_mean(e.key, allowed));
  }
}

ClockConfig parse_clock(const ConfigNode* n, Errors& errors) {
  ClockConfig c;
  if (!n) return c;
  if (!n->is_map()) {
    errors.add(n->location(), "", "clock", "expected a mapping {dt, duration, max_ticks}");
    return c;
  }
  check_known_keys(*n, kClockKeys, "", "clock.", "clock key", errors);
  try {
    if (const ConfigNode* v = n->find("dt")) {
      c.dt = as_double(*v, "", "clock.dt");
      if (!(c.dt > 0.0) || !std::isfinite(c.dt)) fail(*v, "", "clock.dt", "must be a positive number of seconds");
    }
    if (const ConfigNode* v = n->find("duration")) {
      const double d = as_double(*v, "", "clock.duration");
      if (!(d > 0.0) || !std::isfinite(d)) fail(*v, "", "clock.duration", "must be a positive number of seconds");
      c.duration = d;
      const double ticks = d / c.dt;
      if (!(ticks <= kMaxClockTicks))  // also inf (1e300 / 1e-300)
        fail(*v, "", "clock.duration",
             "duration " + fmt(d) + " s at dt " + fmt(c.dt) + " s is " + fmt(ticks) + " ticks; at most " +
                 fmt(kMaxClockTicks) + " ticks (raise clock.dt or shorten clock.duration)");
    }
    if (const ConfigNode* v = n->find("max_ticks")) {
      c.max_ticks = as_int(*v, "", "clock.max_ticks");
      if (c.max_ticks < 1) fail(*v, "", "clock.max_ticks", "must be at least 1");
    }
  } catch (const ConfigError& e) {
    errors.add(e);
  }
  return c;
}

// Finds one cycle among `remaining` nodes along forward edges; returns node indices in order.
std::vector<int> find_cycle(const std::vector<std::vector<int>>& succ, const std::vector<bool>& remaining) {
  const int n = static_cast<int>(succ.size());
  std::vector<int> color(n, 0), parent(n, -1);
  std::vector<int> cycle;
  std::function<bool(int)> dfs = [&](int u) {
    color[u] = 1;
    for (int v : succ[u]) {
      if (!remaining[v]) continue;
      if (color[v] == 1) {
        cycle.clear();
        for (int x = u; x != v; x = parent[x]) cycle.push_back(x);
        cycle.push_back(v);
        std::reverse(cycle.begin(), cycle.end());
        return true;
      }
      if (color[v] == 0) {
        parent[v] = u;
        if (dfs(v)) return true;
      }
    }
    color[u] = 2;
    return false;
  };
  for (int i = 0; i < n; ++i)
    if (remaining[i] && color[i] == 0 && dfs(i)) return cycle;
  return cycle;
}

}  // namespace

Graph build_graph(const ConfigNode& root, const fs::path& file, const PluginRegistry& registry,
                  const BuildOptions& options) {
  Errors errors;
  Graph g;
  g.file = file;
  g.resolved = root;
  if (!root.is_map()) throw ConfigError(Diagnostic{root.location(), "", "", "a pipeline must be a mapping"});

  check_known_keys(root, pipeline_top_level_keys(), "", "", "top-level key", errors);
  g.clock = parse_clock(root.find("clock"), errors);
  if (const ConfigNode* s = root.find("seed")) {
    try {
      const std::int64_t v = as_int(*s, "", "seed");
      if (v < 0) fail(*s, "", "seed", "must be a non-negative integer");
      g.seed = static_cast<std::uint64_t>(v);
    } catch (const ConfigError& e) {
      errors.add(e);
    }
  }
  if (const ConfigNode* d = root.find("description")) {
    if (d->is_scalar()) g.description = d->text();
    else errors.add(d->location(), "", "description", "expected a string");
  }

  // ---- stages: syntax, types, references
  std::vector<PendingNode> pending;
  const ConfigNode* stages = root.find("stages");
  if (!stages || stages->is_null()) {
    errors.add(stages ? stages->location() : root.location(), "", "stages",
               "a pipeline needs a 'stages:' mapping with at least one stage");
    throw ConfigError(errors.list);
  }
  if (!stages->is_map()) {
    errors.add(stages->location(), "", "stages",
               std::string("expected a mapping of stage names to stages, got ") + stages->kind_name());
    throw ConfigError(errors.list);
  }
  static const std::regex name_re("[A-Za-z_][A-Za-z0-9_]*");
  const std::vector<std::string> all_types = registry.type_names();
  for (const auto& e : stages->entries()) {
    PendingNode p;
    p.name = e.key;
    p.node = &e.value;
    if (!std::regex_match(e.key, name_re)) {
      errors.add(e.key_location, e.key, "",
                 "stage names are letters, digits and '_' (no dots), starting with a letter");
      continue;
    }
    if (!e.value.is_map()) {
      errors.add(e.value.location(), e.key, "",
                 std::string("expected a mapping {type, params, inputs}, got ") + e.value.kind_name());
      continue;
    }
    check_known_keys(e.value, kStageKeys, e.key, "", "stage key", errors);
    const ConfigNode* type = e.value.find("type");
    if (!type) {
      errors.add(e.value.location(), e.key, "type", "missing 'type' (e.g. type: map.tsdf)");
      continue;
    }
    if (!type->is_scalar()) {
      errors.add(type->location(), e.key, "type", "expected a stage type name");
      continue;
    }
    p.spec = registry.find(type->text());
    if (!p.spec) {
      errors.add(type->location(), e.key, "type",
                 "unknown stage type '" + shown(type->text()) + "'" + did_you_mean(type->text(), all_types) +
                     "; 'augplan plugins' lists the known types");
    }
    if (const ConfigNode* r = e.value.find("rate")) {
      try {
        const double hz = as_double(*r, e.key, "rate");
        if (!(hz > 0.0)) fail(*r, e.key, "rate", "must be a positive rate in Hz");
        p.rate = hz;
      } catch (const ConfigError& err) {
        errors.add(err);
      }
    }
    if (const ConfigNode* ins = e.value.find("inputs")) {
      if (ins->is_null()) {
      } else if (!ins->is_map()) {
        errors.add(ins->location(), e.key, "inputs",
                   std::string("expected a mapping of input ports to 'stage.port', got ") + ins->kind_name());
      } else {
        for (const auto& ie : ins->entries()) {
          PendingInput in;
          in.port = ie.key;
          in.where = ie.value.location();
          std::string raw;
          const ConfigNode& v = ie.value;
          if (v.is_scalar()) {
            raw = v.text();
          } else if (v.is_map()) {
            for (const auto& fe : v.entries())
              if (fe.key != "from" && fe.key != "back_edge")
                errors.add(fe.key_location, e.key, "inputs." + ie.key + "." + fe.key,
                           "unknown input key '" + fe.key + "' (expected 'from' and 'back_edge')" +
                               did_you_mean(fe.key, {"from", "back_edge"}));
            const ConfigNode* from = v.find("from");
            if (!from || !from->is_scalar()) {
              errors.add(v.location(), e.key, "inputs." + ie.key, "expected 'from: stage.port'");
              continue;
            }
            raw = from->text();
            if (const ConfigNode* be = v.find("back_edge")) {
              try {
                if (as_bool(*be, e.key, "inputs." + ie.key + ".back_edge")) raw += "~";
              } catch (const ConfigError& err) {
                errors.add(err);
              }
            }
          } else {
            errors.add(v.location(), e.key, "inputs." + ie.key,
                       "expected 'stage.port' (append '~' for a back edge), got " + describe(v));
            continue;
          }
          in.text = raw;
          if (!parse_reference(raw, in.source_stage, in.source_port, in.back_edge)) {
            errors.add(v.location(), e.key, "inputs." + ie.key,
                       "expected 'stage.port' (append '~' for a back edge), got '" + shown(raw) + "'");
            continue;
          }
          p.inputs.push_back(in);
        }
      }
    }
    pending.push_back(std::move(p));
  }

  // ---- edges and their ports
  std::map<std::string, int> index_of;
  for (std::size_t i = 0; i < pending.size(); ++i) index_of[pending[i].name] = static_cast<int>(i);
  std::vector<std::string> stage_names;
  for (const auto& p : pending) stage_names.push_back(p.name);
  const int n = static_cast<int>(pending.size());
  std::vector<std::vector<int>> succ(n);
  std::vector<int> indeg(n, 0);
  for (int i = 0; i < n; ++i) {
    auto& p = pending[i];
    if (!p.spec) continue;
    std::vector<std::string> port_names;
    for (const auto& s : p.spec->inputs) port_names.push_back(s.name);
    for (const auto& in : p.inputs) {
      const bool declared = std::any_of(p.spec->inputs.begin(), p.spec->inputs.end(),
                                        [&](const InputSpec& s) { return s.name == in.port; });
      if (!declared) {
        std::string list;
        for (const auto& s : port_names) list += (list.empty() ? "" : ", ") + s;
        errors.add(in.where, p.name, "inputs." + in.port,
                   "unknown input port '" + in.port + "' of " + p.spec->type +
                       did_you_mean(in.port, port_names) +
                       (list.empty() ? "; it has no inputs" : "; its inputs are: " + list));
        continue;
      }
      auto it = index_of.find(in.source_stage);
      if (it == index_of.end()) {
        errors.add(in.where, p.name, "inputs." + in.port,
                   "unknown stage '" + in.source_stage + "'" + did_you_mean(in.source_stage, stage_names));
        continue;
      }
      const PendingNode& src = pending[it->second];
      if (!src.spec) continue;  // already reported
      std::vector<std::string> outs;
      for (const auto& o : src.spec->outputs) outs.push_back(o.name);
      if (std::find(outs.begin(), outs.end(), in.source_port) == outs.end()) {
        std::string list;
        for (const auto& o : outs) list += (list.empty() ? "" : ", ") + o;
        errors.add(in.where, p.name, "inputs." + in.port,
                   "stage '" + src.name + "' (" + src.spec->type + ") has no output '" +
                       in.source_port + "'" + did_you_mean(in.source_port, outs) +
                       (list.empty() ? "; it has no outputs" : "; its outputs are: " + list));
        continue;
      }
      if (!in.back_edge) {
        succ[it->second].push_back(i);
        ++indeg[i];
      }
    }
  }
  if (!errors.list.empty()) throw ConfigError(errors.list);

  // ---- topological order (Kahn; ties in file order), cycles
  std::vector<int> order;
  {
    // Always the ready stage that comes first in the file: a min-heap of indices gives the
    // order a scan for the lowest ready index gives, in O(n log n) instead of O(n^2).
    std::vector<int> deg = indeg;
    std::vector<bool> done(n, false);
    std::priority_queue<int, std::vector<int>, std::greater<int>> ready;
    for (int i = 0; i < n; ++i)
      if (deg[i] == 0) ready.push(i);
    while (!ready.empty()) {
      const int pick = ready.top();
      ready.pop();
      done[pick] = true;
      order.push_back(pick);
      for (int v : succ[pick])
        if (--deg[v] == 0) ready.push(v);
    }
    if (static_cast<int>(order.size()) < n) {
      std::vector<bool> remaining(n);
      for (int i = 0; i < n; ++i) remaining[i] = !done[i];
      const std::vector<int> cyc = find_cycle(succ, remaining);
      std::string chain;
      for (int c : cyc) chain += pending[c].name + " -> ";
      chain += pending[cyc.front()].name;
      // Report at the input that closes the cycle (of the first stage, fed by the last).
      const PendingNode& head = pending[cyc.front()];
      Location where = head.node->location();
      std::string key;
      for (const auto& in : head.inputs)
        if (in.source_stage == pending[cyc.back()].name && !in.back_edge) {
          where = in.where;
          key = "inputs." + in.port;
        }
      throw ConfigError(Diagnostic{where, head.name, key,
                                   "cycle without a back edge: " + chain +
                                       "; mark one input of the loop as a back edge with a "
                                       "trailing '~' (e.g. '" + pending[cyc.back()].name + ".port~')"});
    }
  }

  // ---- nodes in order: params, types, check hooks
  std::vector<int> position(n);
  for (int k = 0; k < n; ++k) position[order[k]] = k;
  g.nodes.resize(n);
  for (int k = 0; k < n; ++k) {
    const PendingNode& p = pending[order[k]];
    GraphNode& node = g.nodes[k];
    node.name = p.name;
    node.spec = p.spec;
    node.library = registry.library_of(p.spec->type);
    node.rate_hz = p.rate;
    node.where = p.node->location();
    node.seed = derive_seed(g.seed, p.name);

    // Parameters.
    std::map<std::string, ParamValue, std::less<>> values;
    const ConfigNode* params = p.node->find("params");
    std::vector<std::string> param_names;
    for (const auto& ps : p.spec->params) param_names.push_back(ps.name);
    if (params && !params->is_null() && !params->is_map()) {
      errors.add(params->location(), p.name, "params",
                 std::string("expected a mapping of parameters, got ") + params->kind_name());
      params = nullptr;
    }
    if (params && params->is_map()) {
      for (const auto& pe : params->entries()) {
        if (std::find(param_names.begin(), param_names.end(), pe.key) == param_names.end())
          errors.add(pe.key_location, p.name, "params." + pe.key,
                     "unknown parameter '" + pe.key + "' for " + p.spec->type +
                         did_you_mean(pe.key, param_names) + "; 'augplan inspect " +
                         p.spec->type + "' lists its parameters");
      }
    }
    for (const auto& ps : p.spec->params) {
      const ConfigNode* v = params && params->is_map() ? params->find(ps.name) : nullptr;
      if (v && !v->is_null()) {
        try {
          values[ps.name] = convert_param(ps, *v, options.output_dir, p.name);
        } catch (const ConfigError& e) {
          errors.add(e);
        }
      } else if (ps.default_value) {
        ParamValue def = *ps.default_value;
        if (ps.type == ParamType::OutputPath) {
          fs::path out(std::get<std::string>(def));
          if (out.is_relative()) out = options.output_dir / out;
          def = out.lexically_normal().string();
        }
        values[ps.name] = def;
      } else if (!ps.optional) {
        errors.add(params ? params->location() : p.node->location(), p.name, "params." + ps.name,
                   "missing required parameter '" + ps.name + "' (" + to_string(ps.type) +
                       (ps.unit.empty() ? "" : ", " + ps.unit) + "): " + ps.doc);
      }
    }
    node.params = Params(std::move(values));

    // Inputs in spec order.
    for (const auto& is : p.spec->inputs) {
      InputBinding b;
      b.spec = &is;
      for (const auto& in : p.inputs) {
        if (in.port != is.name) continue;
        b.connected = true;
        b.back_edge = in.back_edge;
        b.source_node = position[index_of[in.source_stage]];
        b.source_text = in.text;
        b.where = in.where;
        const StageSpec* src = pending[index_of[in.source_stage]].spec;
        for (std::size_t o = 0; o < src->outputs.size(); ++o)
          if (src->outputs[o].name == in.source_port) b.source_output = static_cast<int>(o);
      }
      if (!b.connected && is.required) {
        const ConfigNode* ins = p.node->find("inputs");
        errors.add(ins ? ins->location() : p.node->location(), p.name, "inputs." + is.name,
                   "required input '" + is.name + "' (" + is.type + ") is not connected: " + is.doc);
      }
      node.inputs.push_back(b);
    }
    for (const auto& os : p.spec->outputs) node.types.outputs[os.name] = os.type;
  }
  if (!errors.list.empty()) throw ConfigError(errors.list);

  // Types flow along forward edges in order; back edges are checked after everything is known.
  auto input_type = [&](const InputBinding& b) {
    const GraphNode& src = g.nodes[b.source_node];
    return src.types.outputs.at(src.spec->outputs[b.source_output].name);
  };
  auto check_edge = [&](GraphNode& node, const InputBinding& b) {
    const std::string got = input_type(b);
    const std::string& want = b.spec->type;
    if (want != kAnyType && got != kAnyType && got != want)
      errors.add(b.where, node.name, "inputs." + b.spec->name,
                 "input '" + b.spec->name + "' expects " + want + " but '" + b.source_text +
                     "' carries " + got);
  };
  for (auto& node : g.nodes) {
    bool ok = true;
    for (const auto& b : node.inputs) {
      if (!b.connected) continue;
      node.types.inputs[b.spec->name] = input_type(b);
      if (!b.back_edge) {
        const std::size_t before = errors.list.size();
        check_edge(node, b);
        ok = ok && errors.list.size() == before;
      }
    }
    if (ok && node.spec->check) {
      try {
        node.spec->check(node.params, node.types);
      } catch (const ParamError& e) {
        const ConfigNode* params = g.resolved.find("stages")->find(node.name)->find("params");
        const ConfigNode* v = params && params->is_map() ? params->find(e.key()) : nullptr;
        errors.add(v ? v->location() : node.where, node.name, "params." + e.key(), e.what());
      } catch (const std::exception& e) {
        errors.add(node.where, node.name, "", e.what());
      }
    }
  }
  for (auto& node : g.nodes)
    for (const auto& b : node.inputs)
      if (b.connected && b.back_edge) {
        node.types.inputs[b.spec->name] = input_type(b);
        check_edge(node, b);
      }
  if (!errors.list.empty()) throw ConfigError(errors.list);

  // Levels for parallel execution.
  for (auto& node : g.nodes) {
    node.level = 0;
    for (const auto& b : node.inputs)
      if (b.connected && !b.back_edge)
        node.level = std::max(node.level, g.nodes[b.source_node].level + 1);
  }
  return g;
}

std::string to_dot(const Graph& g) {
  std::ostringstream s;
  s << "digraph pipeline {\n  rankdir=LR;\n  node [shape=record, fontname=\"Helvetica\"];\n";
  for (const auto& n : g.nodes)
    s << "  \"" << n.name << "\" [label=\"{" << n.name << "|" << n.spec->type << "}\"];\n";
  for (const auto& n : g.nodes) {
    for (const auto& b : n.inputs) {
      if (!b.connected) continue;
      const GraphNode& src = g.nodes[b.source_node];
      s << "  \"" << src.name << "\" -> \"" << n.name << "\" [label=\""
        << src.spec->outputs[b.source_output].name << " -> " << b.spec->name << "\"";
      if (b.back_edge) s << ", style=dashed, constraint=false";
      s << "];\n";
    }
  }
  s << "}\n";
  return s.str();
}

}  // namespace augplan
