#include "sweep_functions.hpp"

#include <fnmatch.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <set>

#include "augplan/runtime/config_node.hpp"
#include "augplan/runtime/diagnostics.hpp"
#include "grid.hpp"

namespace augplan::sweep {

namespace fs = std::filesystem;

namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t") - a + 1);
}

std::string unquote(const std::string& s) {
  if (s.size() >= 2 && (s.front() == '"' || s.front() == '\'') && s.back() == s.front()) return s.substr(1, s.size() - 2);
  return s;
}

struct Call {
  std::string name;
  std::vector<std::string> positional;
  std::vector<std::pair<std::string, std::string>> keyword;
};

bool is_identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

std::optional<Call> parse_call(const std::string& value, const std::string& what) {
  const std::string v = trim(value);
  const auto open = v.find('(');
  if (open == std::string::npos || v.back() != ')' || !is_identifier(v.substr(0, open))) return std::nullopt;
  Call c;
  c.name = v.substr(0, open);
  const std::string inner = trim(v.substr(open + 1, v.size() - open - 2));
  if (inner.empty()) return c;
  std::vector<std::string> args;
  try {
    args = split_top_level(inner);
  } catch (const std::invalid_argument& e) {
    throw GridError(what + ": " + c.name + "(...): " + e.what());
  }
  for (const auto& raw : args) {
    const std::string a = trim(raw);
    const auto eq = a.find('=');
    if (eq != std::string::npos && is_identifier(trim(a.substr(0, eq))))
      c.keyword.emplace_back(trim(a.substr(0, eq)), trim(a.substr(eq + 1)));
    else if (!c.keyword.empty())
      throw GridError(what + ": " + c.name + "(...): positional argument '" + a + "' after a keyword argument");
    else
      c.positional.push_back(a);
  }
  return c;
}

struct Number {
  bool integer = true;
  long long i = 0;
  double d = 0;
};

Number number(const std::string& text, const std::string& what, const char* arg) {
  Number n;
  const std::string t = trim(text);
  std::size_t used = 0;
  bool too_large = false;
  try {
    if (t.find_first_of(".eE") == std::string::npos && t.find("inf") == std::string::npos) {
      n.i = std::stoll(t, &used);
      n.d = static_cast<double>(n.i);
    } else {
      n.integer = false;
      n.d = std::stod(t, &used);
    }
  } catch (const std::out_of_range&) {
    too_large = true;
  } catch (const std::invalid_argument&) {
    used = 0;
  }
  if (too_large)
    throw GridError(what + ": range(...): " + arg + " '" + t +
                    "' is out of range (integers must fit 64 bits, floats must be finite)");
  if (t.empty() || used != t.size() || !std::isfinite(n.d))
    throw GridError(what + ": range(...): " + arg + " must be a finite number, not '" + t + "'");
  return n;
}

std::string format_double(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.12g", x);
  std::string s = buf;
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // stays a real number in YAML
  return s;
}

// A value count for messages: exact up to 10^15, else "1.23e+18".
std::string count_text(long double n) {
  char buf[64];
  if (!std::isfinite(n)) return "too many";
  if (n <= 1e15L) std::snprintf(buf, sizeof buf, "%.0Lf", n);
  else std::snprintf(buf, sizeof buf, "%.3Lg", n);
  return buf;
}

std::vector<std::string> expand_range(const Call& c, const std::string& what, long long max_values) {
  std::string start, stop, step = "1";
  const std::size_t given = c.positional.size() + c.keyword.size();
  if (given < 1 || given > 3)
    throw GridError(what + ": range(start, stop[, step]) takes 1 to 3 arguments, got " + std::to_string(given));
  if (c.positional.empty()) {
    start = "0";
  } else if (c.positional.size() == 1 && c.keyword.empty()) {
    start = "0";
    stop = c.positional[0];
  } else {
    start = c.positional[0];
    if (c.positional.size() >= 2) stop = c.positional[1];
    if (c.positional.size() == 3) step = c.positional[2];
  }
  for (const auto& [k, v] : c.keyword) {
    if (k == "start") start = v;
    else if (k == "stop") stop = v;
    else if (k == "step") step = v;
    else throw GridError(what + ": range(...) has no argument '" + k + "' (start, stop, step)");
  }
  const Number a = number(start, what, "start"), b = number(stop, what, "stop"), s = number(step, what, "step");
  if (s.d == 0) throw GridError(what + ": range(...): step must not be 0");
  const bool integer = a.integer && b.integer && s.integer;
  // The number of values, known before any is built (a typo must not build 10^18 strings). In
  // 128 bits / long double: stop - start and start + k * step overflow int64 for far bounds.
  long double count = 0;
  if (integer) {
    const __int128 span = static_cast<__int128>(b.i) - a.i, st = s.i;
    if (st > 0 && span > 0) count = static_cast<long double>((span + st - 1) / st);
    if (st < 0 && span < 0) count = static_cast<long double>((-span - st - 1) / -st);
  } else {
    // x_k = start + k * step (no accumulated rounding), k < (stop - start) / step.
    const double n = std::ceil((b.d - a.d) / s.d - 1e-9);  // inf when stop - start overflows
    count = std::max(0.0L, static_cast<long double>(n));
  }
  const std::string call = trim(c.name) + "(" + start + ", " + stop + ", " + step + ")";
  if (count > 1e7L)
    throw GridError(what + ": " + call + " has " + count_text(count) + " values, more than 10^7");
  if (count > static_cast<long double>(max_values))
    throw GridError(what + ": " + call + " has " + count_text(count) + " values, more than the limit of " +
                    std::to_string(max_values) + " cells (--max-cells N raises it)");
  if (count == 0) throw GridError(what + ": " + call + " is empty");
  const long long n = static_cast<long long>(count);
  std::vector<std::string> out;
  out.reserve(static_cast<std::size_t>(n));
  for (long long k = 0; k < n; ++k) {
    if (integer) {
      out.push_back(std::to_string(static_cast<long long>(a.i + static_cast<__int128>(k) * s.i)));
      continue;
    }
    out.push_back(format_double(a.d + static_cast<double>(k) * s.d));
    // Values are monotonic, so two that print the same are neighbours.
    if (k > 0 && out.back() == out[out.size() - 2])
      throw GridError(what + ": " + call + ": the step is too small for these values: two of them print as " +
                      out.back() + " (12 significant digits)");
  }
  return out;
}

std::vector<std::string> patterns_of(const std::string& arg) {
  std::string a = trim(arg);
  std::vector<std::string> out;
  if (a.size() >= 2 && a.front() == '[' && a.back() == ']') {
    const std::string inner = trim(a.substr(1, a.size() - 2));
    if (!inner.empty())
      for (const auto& p : split_top_level(inner)) out.push_back(unquote(trim(p)));
  } else {
    out.push_back(unquote(a));
  }
  return out;
}

std::vector<std::string> expand_glob(const std::string& key, const Call& c, const fs::path& pipeline,
                                     const std::string& what) {
  if (c.positional.size() != 1)
    throw GridError(what + ": glob(include[, exclude=...]) takes one pattern or [list] of patterns");
  std::vector<std::string> include, exclude;
  try {
    include = patterns_of(c.positional[0]);
    for (const auto& [k, v] : c.keyword) {
      if (k != "exclude") throw GridError(what + ": glob(...) has no argument '" + k + "' (include, exclude)");
      exclude = patterns_of(v);
    }
  } catch (const std::invalid_argument& e) {
    throw GridError(what + ": glob(...): " + e.what());
  }
  std::vector<std::string> choices;
  try {
    choices = declared_choices(key, pipeline);
  } catch (const GridError& e) {
    throw GridError(what + ": " + e.what());
  }
  auto matches = [](const std::vector<std::string>& pats, const std::string& s) {
    return std::any_of(pats.begin(), pats.end(), [&](const std::string& p) { return ::fnmatch(p.c_str(), s.c_str(), 0) == 0; });
  };
  std::vector<std::string> out;
  for (const auto& ch : choices)
    if (matches(include, ch) && !matches(exclude, ch)) out.push_back(ch);
  if (out.empty()) {
    std::string list;
    for (const auto& ch : choices) list += (list.empty() ? "" : ", ") + ch;
    throw GridError(what + ": glob(...) matches none of " + key + "'s choices (" + list + ")");
  }
  return out;
}

}  // namespace

std::vector<std::string> declared_choices(const std::string& key_in, const fs::path& pipeline) {
  std::string key = key_in;
  while (!key.empty() && key[0] == '+') key.erase(0, 1);
  if (key.rfind("vars.", 0) != 0 || key.find('.', 5) != std::string::npos)
    throw GridError("glob(...) applies to a pipeline variable vars.NAME whose include files are its choices, not '" +
                    key + "'");
  const std::string var = key.substr(5), ref = "${" + var + "}";
  ConfigNode root;
  try {
    root = load_yaml_file(pipeline);
  } catch (const ConfigError& e) {
    throw GridError(e.diagnostics().front().str());
  }
  std::vector<const ConfigNode*> includes;
  if (const ConfigNode* inc = root.find("include")) {
    if (inc->is_scalar()) includes.push_back(inc);
    if (inc->is_sequence())
      for (const auto& i : inc->items()) includes.push_back(&i);
  }
  std::optional<std::set<std::string>> choices;
  for (const ConfigNode* inc : includes) {
    if (!inc->is_scalar() || inc->text().find(ref) == std::string::npos) continue;
    const fs::path p(inc->text());
    const std::string name = p.filename().string();
    const auto at = name.find(ref);
    if (at == std::string::npos || p.parent_path().string().find("${") != std::string::npos) continue;
    const std::string prefix = name.substr(0, at), suffix = name.substr(at + ref.size());
    if ((prefix + suffix).find("${") != std::string::npos) continue;
    const fs::path dir = pipeline.parent_path() / p.parent_path();
    std::set<std::string> found;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      const std::string f = e.path().filename().string();
      if (!e.is_regular_file() || f.size() <= prefix.size() + suffix.size()) continue;
      if (f.compare(0, prefix.size(), prefix) != 0 || f.compare(f.size() - suffix.size(), suffix.size(), suffix) != 0)
        continue;
      found.insert(f.substr(prefix.size(), f.size() - prefix.size() - suffix.size()));
    }
    if (!choices) {
      choices = found;
    } else {  // a value must resolve every include that names the variable
      std::set<std::string> both;
      std::set_intersection(choices->begin(), choices->end(), found.begin(), found.end(), std::inserter(both, both.end()));
      choices = both;
    }
  }
  if (!choices || choices->empty())
    throw GridError(key + " has no declared choices: no include of " + pipeline.string() + " names " + ref +
                    " in a file name that matches files");
  return {choices->begin(), choices->end()};
}

std::optional<std::vector<std::string>> expand_sweep_function(const std::string& key, const std::string& value,
                                                              const fs::path& pipeline, const std::string& what,
                                                              long long max_values) {
  const std::optional<Call> c = parse_call(value, what);
  if (!c) {
    // Unquoted text that starts like one of our calls but is not one (a missing ')', text after
    // it, a YAML flow list that split it at a comma) would otherwise be swept as a plain string
    // and fail in every cell without naming where it was written.
    const std::string v = trim(value);
    for (const char* name : {"range", "choice", "glob"}) {
      if (v.rfind(std::string(name) + "(", 0) != 0) continue;
      std::string why = "text after its closing ')'";
      try {
        (void)split_top_level(v);
      } catch (const std::invalid_argument& e) {
        why = e.what();
        // "range(0" without a comma: most likely the first piece of a call a flow list split.
        if (v.find(',') == std::string::npos)
          why += " (a YAML flow list [a, b] splits a call at its commas: write such a list one '- item' per line)";
      }
      throw GridError(what + ": '" + v + "' is not a complete " + name + "(...) call: " + why);
    }
    return std::nullopt;
  }
  if (c->name == "range") return expand_range(*c, what, max_values);
  if (c->name == "choice") {
    if (!c->keyword.empty() || c->positional.empty())
      throw GridError(what + ": choice(a, b, ...) takes one or more values");
    return c->positional;
  }
  if (c->name == "glob") return expand_glob(key, *c, pipeline, what);
  static const std::set<std::string> kUnsupported = {"sort", "shuffle", "interval", "tag", "extend_list"};
  if (kUnsupported.count(c->name))
    throw GridError(what + ": Hydra's " + c->name + "(...) is not offered by augplan sweep (range, choice, glob are)");
  return std::nullopt;  // e.g. a string that merely looks like a call
}

}  // namespace augplan::sweep
