#include "grid.hpp"

#include <algorithm>
#include <limits>
#include <set>

#include "augplan/runtime/config_node.hpp"
#include "augplan/runtime/diagnostics.hpp"
#include "augplan/runtime/pipeline_loader.hpp"
#include "sweep_functions.hpp"

namespace augplan::sweep {
namespace fs = std::filesystem;

std::vector<std::string> Cell::overrides(const Grid& grid) const {
  std::vector<std::string> out = grid.fixed;
  for (std::size_t a = 0; a < grid.axes.size(); ++a) out.push_back(grid.axes[a].key + "=" + values[a]);
  out.push_back("++seed=" + std::to_string(seed));  // ++: the pipeline may not set a seed
  return out;
}

std::vector<Location> Cell::origins(const Grid& grid) const {
  std::vector<Location> out;
  for (std::size_t i = 0; i < grid.fixed.size(); ++i)
    out.push_back(i < grid.fixed_where.size() ? grid.fixed_where[i] : Location{});
  for (std::size_t a = 0; a < grid.axes.size(); ++a) {
    const Axis& axis = grid.axes[a];
    // The value's index in the axis: cells hold the text, the axis its origins.
    Location where;
    if (!axis.where.empty()) {
      const auto it = std::find(axis.values.begin(), axis.values.end(), values[a]);
      const auto k = static_cast<std::size_t>(it - axis.values.begin());
      if (k < axis.where.size()) where = axis.where[k];
    }
    out.push_back(where);
  }
  out.push_back(grid.seed_where);
  return out;
}

std::vector<std::string> split_top_level(const std::string& text) {
  std::vector<std::string> parts;
  std::string cur;
  std::vector<char> open;  // expected closing brackets
  char quote = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quote) {
      cur += c;
      if (c == '\\' && quote == '"' && i + 1 < text.size()) {
        cur += text[++i];
      } else if (c == quote) {
        quote = 0;
      }
      continue;
    }
    if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '[' || c == '{' || c == '(') {
      open.push_back(c == '[' ? ']' : c == '{' ? '}' : ')');
    } else if (c == ']' || c == '}' || c == ')') {
      if (open.empty() || open.back() != c)
        throw std::invalid_argument(std::string("unbalanced '") + c + "' at position " + std::to_string(i + 1));
      open.pop_back();
    } else if (c == ',' && open.empty()) {
      if (cur.empty()) throw std::invalid_argument("empty value at position " + std::to_string(i + 1));
      parts.push_back(cur);
      cur.clear();
      continue;
    }
    cur += c;
  }
  if (quote) throw std::invalid_argument(std::string("unterminated ") + quote + " quote");
  if (!open.empty()) throw std::invalid_argument(std::string("missing '") + open.back() + "'");
  if (cur.empty()) {
    if (parts.empty()) return {""};  // `key=` sets an empty value, as in Hydra
    throw std::invalid_argument("empty value at the end");
  }
  parts.push_back(cur);
  return parts;
}

namespace {

// The key as the loader sees it (no +/++ prefix), to detect the same key given twice.
std::string bare_key(const std::string& key) {
  std::size_t i = 0;
  while (i < key.size() && key[i] == '+') ++i;
  return key.substr(i);
}

void check_override(const std::string& text, int index, const std::string& what) {
  try {
    (void)parse_override(text, index);
  } catch (const ConfigError& e) {
    throw GridError(what + ": " + e.diagnostics().front().message);
  }
}

// Fixed overrides and their origins stay parallel even when `fixed` was filled without them.
void add_fixed(Grid& g, const std::string& text, const Location& where) {
  g.fixed_where.resize(g.fixed.size());
  g.fixed.push_back(text);
  g.fixed_where.push_back(where);
}

void check_unique_keys(const Grid& g, const std::string& where) {
  std::set<std::string> seen;
  auto add = [&](const std::string& key) {
    if (!seen.insert(bare_key(key)).second) throw GridError(where + ": key '" + bare_key(key) + "' is given twice");
  };
  for (const auto& f : g.fixed)
    if (!f.empty() && f[0] != '~') add(f.substr(0, f.find('=')));
  for (const auto& a : g.axes) add(a.key);
}

}  // namespace

void add_cli_arguments(Grid& grid, const std::vector<std::string>& args, bool multirun, int arg_offset,
                       long long max_cells) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    const int pos = arg_offset + static_cast<int>(i);
    const std::string what = "argument " + std::to_string(pos) + " '" + arg + "'";
    const Location where{"<command line>", 1, pos};
    const auto eq = arg.find('=');
    if (!arg.empty() && arg[0] == '~') {  // deletion: never swept
      check_override(arg, pos, what);
      add_fixed(grid, arg, where);
      continue;
    }
    if (eq == std::string::npos || eq == 0) throw GridError(what + ": expected key=value or key=v1,v2,...");
    const std::string key = arg.substr(0, eq);
    std::vector<std::string> values;
    try {
      values = split_top_level(arg.substr(eq + 1));
    } catch (const std::invalid_argument& e) {
      throw GridError(what + ": " + e.what());
    }
    bool swept_by_function = false;
    std::vector<std::string> expanded;
    for (const auto& v : values) {
      if (auto f = expand_sweep_function(key, v, grid.pipeline, what, max_cells)) {
        swept_by_function = true;
        expanded.insert(expanded.end(), f->begin(), f->end());
      } else {
        expanded.push_back(v);
      }
    }
    values = std::move(expanded);
    if (swept_by_function && !multirun)
      throw GridError(what + ": sweep functions (range, choice, glob) need -m (multirun)");
    // Refused before checking each value: a million checks take longer than the answer.
    if (static_cast<long long>(values.size()) > max_cells)
      throw GridError(what + ": " + std::to_string(values.size()) + " values, more than the limit of " +
                      std::to_string(max_cells) + " cells (--max-cells N raises it)");
    for (const auto& v : values) check_override(key + "=" + v, pos, what);
    if (values.size() == 1 && !swept_by_function) {
      add_fixed(grid, arg, where);
      continue;
    }
    if (values.size() == 1) {
      add_fixed(grid, key + "=" + values[0], where);
      continue;
    }
    if (!multirun)
      throw GridError(what + ": several values need -m (multirun); to set a list write " + key + "=[" +
                      arg.substr(eq + 1) + "]");
    if (std::set<std::string>(values.begin(), values.end()).size() != values.size())
      throw GridError(what + ": a value is listed twice");
    grid.axes.push_back({key, values, std::vector<Location>(values.size(), where)});
  }
  check_unique_keys(grid, "sweep arguments");
}

namespace {

std::string quote_yaml(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// YAML flow text of a node, as an override value.
std::string flow(const ConfigNode& n) {
  switch (n.kind()) {
    case ConfigNode::Kind::Null:
      return "null";
    case ConfigNode::Kind::Scalar:
      return n.quoted() ? quote_yaml(n.text()) : n.text();
    case ConfigNode::Kind::Sequence: {
      std::string s = "[";
      for (std::size_t i = 0; i < n.items().size(); ++i) s += (i ? ", " : "") + flow(n.items()[i]);
      return s + "]";
    }
    case ConfigNode::Kind::Map: {
      std::string s = "{";
      for (std::size_t i = 0; i < n.entries().size(); ++i)
        s += (i ? ", " : "") + n.entries()[i].key + ": " + flow(n.entries()[i].value);
      return s + "}";
    }
  }
  return "";
}

[[noreturn]] void fail_at(const ConfigNode& n, const std::string& msg) { throw GridError(n.location().str() + ": " + msg); }

// An integer in [min, max], range-checked before any narrowing (3e9 trials must not wrap).
long long integer_of(const ConfigNode& n, const std::string& key, long long min, long long max) {
  if (!n.is_scalar() || n.quoted()) fail_at(n, "'" + key + "' must be an integer");
  const std::string& t = n.text();
  std::size_t used = 0;
  long long v = 0;
  try {
    v = std::stoll(t, &used);
  } catch (const std::out_of_range&) {
    v = !t.empty() && t[0] == '-' ? std::numeric_limits<long long>::min() : std::numeric_limits<long long>::max();
    used = t.size();
  } catch (const std::invalid_argument&) {
    used = 0;
  }
  if (t.empty() || used != t.size()) fail_at(n, "'" + key + "' must be an integer, not '" + t + "'");
  if (v < min) fail_at(n, "'" + key + "' must be at least " + std::to_string(min));
  if (v > max) fail_at(n, "'" + key + "' must be at most " + std::to_string(max) + ", not " + t);
  return v;
}

}  // namespace

Grid load_sweep_file(const fs::path& file, long long max_cells) {
  ConfigNode root;
  try {
    root = load_yaml_file(file);
  } catch (const ConfigError& e) {
    throw GridError(e.diagnostics().front().str());
  }
  if (!root.is_map()) fail_at(root, "a sweep file is a mapping {pipeline, grid, trials, seed, overrides}");
  static const std::vector<std::string> kKeys = {"pipeline", "grid", "trials", "seed", "overrides", "description"};
  for (const auto& e : root.entries())
    if (std::find(kKeys.begin(), kKeys.end(), e.key) == kKeys.end())
      throw GridError(e.key_location.str() + ": unknown key '" + e.key + "'" + did_you_mean(e.key, kKeys) +
                      "; a sweep file has pipeline, grid, trials, seed, overrides, description");
  Grid g;
  const ConfigNode* p = root.find("pipeline");
  if (!p) fail_at(root, "missing 'pipeline'");
  if (!p->is_scalar() || p->text().empty()) fail_at(*p, "'pipeline' must be a file name");
  g.pipeline = fs::absolute(file).parent_path() / p->text();
  g.pipeline = g.pipeline.lexically_normal();
  std::error_code ec;
  const fs::file_status st = fs::status(g.pipeline, ec);
  if (!fs::exists(st)) fail_at(*p, "pipeline '" + g.pipeline.string() + "' not found");
  if (fs::is_directory(st)) fail_at(*p, "pipeline '" + g.pipeline.string() + "' is a directory, not a pipeline file");
  if (const ConfigNode* o = root.find("overrides")) {
    if (!o->is_sequence()) fail_at(*o, "'overrides' must be a list of key=value");
    int i = 0;
    for (const auto& item : o->items()) {
      ++i;
      if (!item.is_scalar()) fail_at(item, "an override is a string key=value");
      const std::string what = item.location().str() + ": override '" + item.text() + "'";
      check_override(item.text(), i, what);
      if (bare_key(item.text().substr(0, item.text().find('='))) == "seed")
        throw GridError(what + ": set the base seed with 'seed:' (and 'trials:' for several seeds)");
      add_fixed(g, item.text(), item.location());
    }
  }
  if (const ConfigNode* grid = root.find("grid")) {
    if (!grid->is_map()) fail_at(*grid, "'grid' must map override keys to lists of values");
    int i = 0;
    for (const auto& e : grid->entries()) {
      ++i;
      const std::string what = e.key_location.str() + ": grid key '" + e.key + "'";
      if (bare_key(e.key) == "seed")
        throw GridError(what + ": 'seed' cannot be swept: use 'trials: N' (seeds seed, seed+1, ...) and 'seed: BASE'");
      // `key:` with nothing after it would sweep over the one value null.
      if (e.value.is_null()) throw GridError(what + ": no values (write " + e.key + ": [v1, v2, ...] or " + e.key + ": v)");
      std::vector<std::string> values;
      std::vector<Location> where;  // per value: the line it was written on
      auto add_value = [&](const ConfigNode& v) {
        const std::string text = flow(v);
        const auto f = v.is_scalar() && !v.quoted()
                           ? expand_sweep_function(e.key, text, g.pipeline,
                                                   v.location().str() + ": grid key '" + e.key + "'", max_cells)
                           : std::nullopt;
        if (f) values.insert(values.end(), f->begin(), f->end());
        else values.push_back(text);
        where.resize(values.size(), v.location());
      };
      if (e.value.is_sequence()) {
        if (e.value.items().empty()) throw GridError(what + ": no values");
        for (const auto& v : e.value.items()) add_value(v);
      } else {
        add_value(e.value);
      }
      // Refused before checking each value: a million checks take longer than the answer.
      if (static_cast<long long>(values.size()) > max_cells)
        throw GridError(what + ": " + std::to_string(values.size()) + " values, more than the limit of " +
                        std::to_string(max_cells) + " cells (--max-cells N raises it)");
      for (const auto& v : values) check_override(e.key + "=" + v, i, what);
      if (std::set<std::string>(values.begin(), values.end()).size() != values.size())
        throw GridError(what + ": a value is listed twice");
      if (values.size() == 1)
        add_fixed(g, e.key + "=" + values[0], where[0]);
      else
        g.axes.push_back({e.key, values, where});
    }
  }
  if (const ConfigNode* t = root.find("trials"))
    g.trials = static_cast<int>(integer_of(*t, "trials", 1, std::numeric_limits<int>::max()));
  if (const ConfigNode* s = root.find("seed")) {
    g.seed = integer_of(*s, "seed", 0, std::numeric_limits<std::int64_t>::max());
    g.seed_given = true;
    g.seed_where = s->location();
    // Cell seeds are seed + trial: the last one must fit too.
    if (g.seed > std::numeric_limits<std::int64_t>::max() - (g.trials - 1))
      fail_at(*s, "'seed' " + s->text() + " + " + std::to_string(g.trials - 1) +
                      " (trials - 1) is past the largest seed " +
                      std::to_string(std::numeric_limits<std::int64_t>::max()));
  }
  check_unique_keys(g, file.string());
  return g;
}

void resolve_seed(Grid& grid) {
  for (const auto& a : grid.axes)
    if (bare_key(a.key) == "seed") throw GridError("'seed' cannot be swept: use --trials N (and --seed BASE)");
  for (const auto& f : grid.fixed)
    if (bare_key(f.substr(0, f.find('='))) == "seed")
      throw GridError("'" + f + "': set the base seed with --seed (or 'seed:' in a sweep file)");
  if (grid.seed_given) return;
  try {
    const ConfigNode cfg = load_pipeline(grid.pipeline, grid.fixed);
    const ConfigNode* s = cfg.find("seed");
    grid.seed = s && s->is_scalar() ? std::stoll(s->text()) : 0;
  } catch (const ConfigError& e) {
    // "<command line> (argument k)" is the k-th fixed override: name where it was written.
    Diagnostic d = e.diagnostics().front();
    const auto k = static_cast<std::size_t>(d.where.column) - 1;
    if (d.where.file == "<command line>" && d.where.column >= 1 && k < grid.fixed_where.size() &&
        !grid.fixed_where[k].file.empty())
      d.where = grid.fixed_where[k];
    throw GridError(d.str());
  } catch (const std::logic_error&) {
    grid.seed = 0;  // not a number: the loader reports it for every cell
  }
}

long long cell_count(const Grid& grid) {
  if (grid.trials < 1) throw GridError("--trials must be at least 1");
  // Cell seeds are seed + trial (trial < trials): the last one must fit int64.
  if (grid.seed > std::numeric_limits<std::int64_t>::max() - (grid.trials - 1))
    throw GridError("base seed " + std::to_string(grid.seed) + " + " + std::to_string(grid.trials - 1) +
                    " (trials - 1) is past the largest seed " +
                    std::to_string(std::numeric_limits<std::int64_t>::max()) + "; use a smaller --seed");
  long long n = grid.trials;
  for (const auto& a : grid.axes) {
    n *= static_cast<long long>(a.values.size());
    if (n > 10'000'000) throw GridError("the sweep has more than 10^7 cells");
  }
  return n;
}

std::vector<Cell> expand(const Grid& grid, long long max_cells) {
  const long long n = cell_count(grid);
  if (n > max_cells)
    throw GridError("the sweep has " + std::to_string(n) + " cells, more than the limit of " +
                    std::to_string(max_cells) + " (--max-cells N raises it)");
  std::vector<Cell> cells;
  cells.reserve(static_cast<std::size_t>(n));
  std::vector<std::size_t> at(grid.axes.size(), 0);
  for (long long i = 0; i < n; ++i) {
    // Mixed-radix digits of i / trials, last axis fastest.
    long long rest = i / grid.trials;
    for (std::size_t a = grid.axes.size(); a-- > 0;) {
      at[a] = static_cast<std::size_t>(rest % static_cast<long long>(grid.axes[a].values.size()));
      rest /= static_cast<long long>(grid.axes[a].values.size());
    }
    Cell c;
    c.index = static_cast<int>(i);
    c.trial = static_cast<int>(i % grid.trials);
    c.seed = grid.seed + c.trial;
    for (std::size_t a = 0; a < grid.axes.size(); ++a) c.values.push_back(grid.axes[a].values[at[a]]);
    cells.push_back(std::move(c));
  }
  return cells;
}

}  // namespace augplan::sweep
