#include "augplan/runtime/pipeline_loader.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <set>

namespace augplan {
namespace fs = std::filesystem;

const std::vector<std::string>& pipeline_top_level_keys() {
  static const std::vector<std::string> keys = {"include", "description", "vars",
                                                "clock",   "seed",        "stages"};
  return keys;
}

namespace {

const char* kCommandLine = "<command line>";

// What one `${...}` text may expand to: doubling variables (a1: "${a0}${a0}", ...) reach 2^40
// bytes in 40 lines without a cycle.
constexpr std::size_t kMaxExpandedBytes = 1u << 20;
// Nodes that whole-node variables (x: ${list}) may copy in one pipeline, as for YAML aliases.
constexpr std::size_t kMaxExpandedNodes = 1'000'000;
// Variables referring to variables: deeper than this is a mistake (and the expansion rounds stop).
constexpr int kMaxVariableDepth = 32;

// `text` for a message: at most 80 characters (not cut inside a UTF-8 sequence).
std::string shown(const std::string& text) {
  if (text.size() <= 80) return text;
  std::size_t n = 77;
  while (n > 0 && (static_cast<unsigned char>(text[n]) & 0xC0) == 0x80) --n;
  return text.substr(0, n) + "...";
}

std::vector<std::string> split_path(const std::string& key) {
  std::vector<std::string> parts;
  std::string cur;
  for (char c : key) {
    if (c == '.') {
      parts.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  parts.push_back(cur);
  return parts;
}

std::string join_path(const std::vector<std::string>& p, std::size_t n = std::string::npos) {
  std::string s;
  for (std::size_t i = 0; i < p.size() && i < n; ++i) s += (i ? "." : "") + p[i];
  return s;
}

Diagnostic override_error(const Override& o, const std::string& msg) {
  return Diagnostic{{kCommandLine, 1, o.index}, "", shown(join_path(o.path)),
                    "override '" + shown(o.text) + "': " + msg};
}

// Offset of the first byte of `text` that is NUL or not part of well-formed UTF-8, or npos
// (the same rule parse_yaml applies to files).
std::size_t first_bad_byte(const std::string& text) {
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    std::size_t n = 0;  // length of the sequence c starts; 0: NUL or no lead byte
    if (c >= 0x01 && c <= 0x7F) n = 1;
    else if (c >= 0xC2 && c <= 0xDF) n = 2;
    else if (c >= 0xE0 && c <= 0xEF) n = 3;
    else if (c >= 0xF0 && c <= 0xF4) n = 4;
    if (n == 0 || i + n > text.size()) return i;
    for (std::size_t k = 1; k < n; ++k)
      if ((static_cast<unsigned char>(text[i + k]) & 0xC0) != 0x80) return i;
    const auto d = n > 1 ? static_cast<unsigned char>(text[i + 1]) : 0x80;
    if ((c == 0xE0 && d < 0xA0) || (c == 0xF0 && d < 0x90) || (c == 0xED && d > 0x9F) || (c == 0xF4 && d > 0x8F))
      return i;  // overlong, surrogate, past U+10FFFF
    i += n;
  }
  return std::string::npos;
}

// ---------------------------------------------------------------- includes

struct IncludeContext {
  const ConfigNode* vars = nullptr;  // root vars (after overrides) for include paths
  const std::vector<Override>* overrides = nullptr;  // the command line's, for included files' vars
  fs::path pipeline_dir;
  std::vector<fs::path> stack;  // canonical paths being loaded, for cycle detection
};

std::string substitute_text(const std::string& text, const Location& loc, const IncludeContext& ctx,
                            std::vector<std::string>* used = nullptr);
void apply_override(ConfigNode& root, const Override& o);

// " (the name comes from override 'vars.x=...' on the command line)" when a variable in `used`
// was set by an override, else "".
std::string override_origin(const std::vector<std::string>& used, const IncludeContext& ctx) {
  if (!ctx.overrides) return "";
  std::string list;
  for (const auto& o : *ctx.overrides)
    if (o.path.size() >= 2 && o.path[0] == "vars" && std::find(used.begin(), used.end(), o.path[1]) != used.end())
      list += (list.empty() ? "'" : ", '") + shown(o.text) + "' (argument " + std::to_string(o.index) + ")";
  return list.empty() ? "" : " (the name comes from the override " + list + " on the command line)";
}

// `from`: the include entry naming `file` (none for the root file); `origin`: which override, if
// any, chose that name (for errors); `parsed`: the file's text already parsed, if it is.
ConfigNode load_with_includes(const fs::path& file, IncludeContext& ctx, const Location& from,
                              const std::string& origin = "", ConfigNode* parsed = nullptr) {
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(file, ec);
  for (const auto& p : ctx.stack) {
    if (p == canonical) {
      std::string chain;
      for (const auto& q : ctx.stack) chain += q.filename().string() + " -> ";
      throw ConfigError(Diagnostic{from, "", "include",
                                   "include cycle: " + chain + canonical.filename().string()});
    }
  }
  ConfigNode node;
  try {
    node = parsed ? std::move(*parsed) : load_yaml_file(file);
  } catch (const ConfigError& e) {
    // An included file that cannot be read at all (missing, a folder, a pipe, a link loop) is
    // reported at the include entry that names it; errors inside the file keep their place.
    const Diagnostic& d = e.diagnostics().front();
    if (ctx.stack.empty() || d.where.line != 0 || d.where.file != file.string()) throw;
    throw ConfigError(Diagnostic{from, "", "include",
                                 (d.message == "file not found" ? "include file not found: " + file.string()
                                                                : "include file " + file.string() + ": " + d.message) +
                                     origin});
  }
  if (node.is_null()) node = ConfigNode::map({file.string(), 1, 1});
  if (!node.is_map())
    throw ConfigError(Diagnostic{node.location(), "", "",
                                 std::string("a pipeline file must be a mapping, got ") +
                                     node.kind_name()});
  ctx.stack.push_back(canonical);

  ConfigNode merged = ConfigNode::map(node.location());
  if (const ConfigNode* inc = node.find("include")) {
    std::vector<const ConfigNode*> entries;
    if (inc->is_scalar()) {
      entries.push_back(inc);
    } else if (inc->is_sequence()) {
      for (const auto& i : inc->items()) entries.push_back(&i);
    } else {
      throw ConfigError(Diagnostic{inc->location(), "", "include",
                                   "expected a file name or a list of file names"});
    }
    // Include paths of an included file may use that file's own variables; the root file's
    // (and the command line's) take precedence, as everywhere else.
    ConfigNode file_vars = ConfigNode::map(node.location());
    const ConfigNode* own = node.find("vars");
    if (own && own->is_map()) file_vars = *own;
    if (ctx.vars) merge_into(file_vars, *ctx.vars);
    // A command-line override of a variable this file defines steers its include paths too
    // (e.g. vars.map=octomap on a pipeline that includes the file declaring `map`).
    if (own && own->is_map() && ctx.overrides) {
      ConfigNode holder = ConfigNode::map({});
      holder.set("vars", file_vars);
      for (const auto& o : *ctx.overrides)
        if (o.path[0] == "vars" && o.path.size() >= 2 && o.op != Override::Op::Add && o.op != Override::Op::Delete &&
            own->find(o.path[1]))
          apply_override(holder, o);
      file_vars = *holder.find("vars");
    }
    IncludeContext file_ctx = ctx;
    file_ctx.vars = &file_vars;
    for (const ConfigNode* e : entries) {
      if (!e->is_scalar())
        throw ConfigError(Diagnostic{e->location(), "", "include", "expected a file name"});
      std::vector<std::string> used;
      const std::string name = substitute_text(e->text(), e->location(), file_ctx, &used);
      const std::string origin = override_origin(used, ctx);
      if (name.empty())
        throw ConfigError(Diagnostic{e->location(), "", "include",
                                     e->text().empty() ? "empty include file name"
                                                       : "include file name '" + shown(e->text()) +
                                                             "' is empty after variable substitution" + origin});
      const fs::path rel = name;
      const fs::path target = rel.is_absolute() ? rel : file.parent_path() / rel;
      merge_into(merged, load_with_includes(target.lexically_normal(), ctx, e->location(), origin));
    }
    node.erase("include");
  }
  merge_into(merged, node);
  ctx.stack.pop_back();
  return merged;
}

// ---------------------------------------------------------------- variables

std::string scalar_of(const ConfigNode& n, const Location& use, const std::string& name) {
  if (!n.is_scalar())
    throw ConfigError(Diagnostic{use, "", "",
                                 "variable '" + name + "' is " + n.kind_name() +
                                     " and cannot be embedded in text"});
  return n.text();
}

// Value of ${name}; nullptr with `text` set for env/builtins.
const ConfigNode* lookup_var(const std::string& name, const Location& use,
                             const IncludeContext& ctx, std::string& text) {
  if (name.empty())
    throw ConfigError(Diagnostic{use, "", "", "empty variable name '${}': expected ${name}, ${env:NAME} or ${pipeline_dir}"});
  if (name.rfind("env:", 0) == 0) {
    const char* v = std::getenv(name.substr(4).c_str());
    if (!v)
      throw ConfigError(Diagnostic{use, "", "",
                                   "environment variable '" + name.substr(4) + "' is not set"});
    text = v;
    return nullptr;
  }
  if (name == "pipeline_dir") {
    text = ctx.pipeline_dir.string();
    return nullptr;
  }
  const ConfigNode* v = ctx.vars ? ctx.vars->find(name) : nullptr;
  if (!v) {
    std::vector<std::string> names = ctx.vars ? ctx.vars->keys() : std::vector<std::string>{};
    throw ConfigError(Diagnostic{use, "", "",
                                 "undefined variable '${" + shown(name) + "}'" +
                                     did_you_mean(name, names) +
                                     "; define it under 'vars:' or with +vars." + shown(name) + "=..."});
  }
  return v;
}

// Names in the ${...} of `text`, in order (an unterminated '${' ends the list).
std::vector<std::string> referenced_names(const std::string& text) {
  std::vector<std::string> names;
  for (std::size_t i = text.find("${"); i != std::string::npos; i = text.find("${", i)) {
    const std::size_t end = text.find('}', i);
    if (end == std::string::npos) break;
    names.push_back(text.substr(i + 2, end - i - 2));
    i = end + 1;
  }
  return names;
}

// Refuses variables that refer back to themselves through other variables' values
// (a: "${b}", b: "${a}"; or a: "${a}${a}"), naming the chain, before any text is expanded:
// a self-doubling variable would grow 2^32-fold before the rounds of expansion ran out.
void check_variable_cycles(const std::string& text, const Location& loc, const IncludeContext& ctx) {
  if (!ctx.vars) return;
  std::vector<std::string> chain;
  std::set<std::string> done;  // expanded without a cycle
  const auto visit = [&](const auto& self, const std::string& t) -> void {
    for (const auto& name : referenced_names(t)) {
      if (done.count(name)) continue;
      if (const auto it = std::find(chain.begin(), chain.end(), name); it != chain.end()) {
        std::string path;
        for (auto k = it; k != chain.end(); ++k) path += shown(*k) + " -> ";
        throw ConfigError(Diagnostic{loc, "", "", "variables refer to each other in a cycle: " + path + shown(name)});
      }
      if (static_cast<int>(chain.size()) >= kMaxVariableDepth)
        throw ConfigError(Diagnostic{loc, "", "", "variables in '" + shown(text) + "' refer to variables more than " +
                                                      std::to_string(kMaxVariableDepth) + " levels deep"});
      const ConfigNode* v = ctx.vars->find(name);
      if (v && v->is_scalar()) {  // others are reported (or not text) when expanded
        chain.push_back(name);
        self(self, v->text());
        chain.pop_back();
      }
      done.insert(name);
    }
  };
  visit(visit, text);
}

// Expands ${...} in text (no whole-node replacement); `used` collects the variable names.
std::string substitute_text(const std::string& text, const Location& loc, const IncludeContext& ctx,
                            std::vector<std::string>* used) {
  check_variable_cycles(text, loc, ctx);
  const auto too_long = [&] {
    throw ConfigError(Diagnostic{loc, "", "", "variables in '" + shown(text) + "' expand to more than " +
                                                  std::to_string(kMaxExpandedBytes >> 20) + " MiB"});
  };
  std::string s = text, out;
  for (int round = 0;; ++round) {
    out.clear();
    std::size_t i = 0;
    bool changed = false;
    while (i < s.size()) {
      const std::size_t start = s.find("${", i);
      if (start == std::string::npos) {
        out += s.substr(i);
        break;
      }
      const std::size_t end = s.find('}', start);
      if (end == std::string::npos)
        throw ConfigError(Diagnostic{loc, "", "", "unterminated '${' in '" + shown(text) + "'"});
      out += s.substr(i, start - i);
      const std::string name = s.substr(start + 2, end - start - 2);
      if (used) used->push_back(name);
      std::string t;
      const ConfigNode* v = lookup_var(name, loc, ctx, t);
      const std::string& value = v ? scalar_of(*v, loc, name) : t;
      if (out.size() + value.size() > kMaxExpandedBytes) too_long();
      out += value;
      i = end + 1;
      changed = true;
    }
    if (out.size() > kMaxExpandedBytes) too_long();
    if (!changed) return out;
    s.swap(out);
    // Past the depth check above, only text that forms new references as it is put together
    // ("$" + "{a}") can go on for more rounds.
    if (round >= kMaxVariableDepth)
      throw ConfigError(Diagnostic{loc, "", "", "variables in '" + shown(text) + "' refer to each other in a cycle"});
  }
}

std::size_t count_nodes(const ConfigNode& n) {
  std::size_t c = 1;
  for (const auto& i : n.items()) c += count_nodes(i);
  for (const auto& e : n.entries()) c += count_nodes(e.value);
  return c;
}

// `copied`: nodes copied by whole-node variables so far (a list of lists of ... doubles too).
void substitute_tree(ConfigNode& n, const IncludeContext& ctx, std::size_t& copied, int depth = 0) {
  if (depth > 64) throw ConfigError(Diagnostic{n.location(), "", "", "variables nest too deeply (a cycle?)"});
  switch (n.kind()) {
    case ConfigNode::Kind::Scalar: {
      const std::string& t = n.text();
      if (t.find("${") == std::string::npos) return;
      // A scalar that is exactly one variable takes the variable's node (lists stay lists).
      if (t.size() > 3 && t.rfind("${", 0) == 0 && t.back() == '}' &&
          t.find("${", 2) == std::string::npos && t.find('}') == t.size() - 1) {
        std::string text;
        check_variable_cycles(t, n.location(), ctx);
        const ConfigNode* v = lookup_var(t.substr(2, t.size() - 3), n.location(), ctx, text);
        const Location use = n.location();
        if (v) {
          copied += count_nodes(*v);
          if (copied > kMaxExpandedNodes)
            throw ConfigError(Diagnostic{use, "", "", "variables expand to more than " +
                                                          std::to_string(kMaxExpandedNodes) + " nodes"});
          ConfigNode copy = *v;
          substitute_tree(copy, ctx, copied, depth + 1);
          if (copy.is_scalar()) {
            n = ConfigNode::scalar(copy.text(), use, copy.quoted());
          } else {
            n = copy;
            n.set_location(use);
          }
        } else {
          n = ConfigNode::scalar(text, use, true);
        }
        return;
      }
      n.set_text(substitute_text(t, n.location(), ctx));
      return;
    }
    case ConfigNode::Kind::Sequence:
      for (auto& i : n.items()) substitute_tree(i, ctx, copied, depth);
      return;
    case ConfigNode::Kind::Map:
      for (auto& e : n.entries()) substitute_tree(e.value, ctx, copied, depth);
      return;
    case ConfigNode::Kind::Null: return;
  }
}

// ---------------------------------------------------------------- overrides

bool settable_without_plus(const std::vector<std::string>& path) {
  // Parameters and inputs are checked against the stage's schema later, so they may be set
  // even where the file leaves them at their defaults; also a stage's rate.
  return path.size() >= 4 && path[0] == "stages" && (path[2] == "params" || path[2] == "inputs");
}

void apply_override(ConfigNode& root, const Override& o) {
  ConfigNode* node = &root;
  for (std::size_t i = 0; i + 1 < o.path.size(); ++i) {
    ConfigNode* child = node->is_map() ? node->find(o.path[i]) : nullptr;
    if (!child) {
      const bool may_create = o.op == Override::Op::Add || o.op == Override::Op::AddOrSet ||
                              (o.op == Override::Op::Set && settable_without_plus(o.path));
      if (!may_create || !(node->is_map() || node->is_null())) {
        std::vector<std::string> keys = node->is_map() ? node->keys() : std::vector<std::string>{};
        throw ConfigError(override_error(
            o, "no key '" + join_path(o.path, i + 1) + "' in the config" +
                   did_you_mean(o.path[i], keys)));
      }
      child = &node->set(o.path[i], ConfigNode::map(o.value.location()), o.value.location());
    }
    if (!child->is_map() && !child->is_null())
      throw ConfigError(override_error(o, "'" + join_path(o.path, i + 1) + "' is " +
                                              child->kind_name() + ", not a mapping"));
    node = child;
  }
  const std::string& leaf = o.path.back();
  ConfigNode* existing = node->is_map() ? node->find(leaf) : nullptr;
  switch (o.op) {
    case Override::Op::Set:
      if (!existing && !settable_without_plus(o.path)) {
        throw ConfigError(override_error(
            o, "no key '" + join_path(o.path) + "' in the config" +
                   did_you_mean(leaf, node->is_map() ? node->keys() : std::vector<std::string>{}) +
                   "; to add it use '+" + o.text + "'"));
      }
      node->set(leaf, o.value, o.value.location());
      return;
    case Override::Op::Add:
      if (existing)
        throw ConfigError(override_error(o, "key '" + join_path(o.path) +
                                                "' already exists; use '++' to replace it"));
      node->set(leaf, o.value, o.value.location());
      return;
    case Override::Op::AddOrSet:
      node->set(leaf, o.value, o.value.location());
      return;
    case Override::Op::Delete:
      if (!existing)
        throw ConfigError(override_error(o, "cannot delete '" + join_path(o.path) +
                                                "': no such key"));
      if (!o.value.is_null() && !(existing->is_scalar() && o.value.is_scalar() &&
                                  existing->text() == o.value.text()))
        throw ConfigError(override_error(o, "cannot delete '" + join_path(o.path) +
                                                "': its value differs"));
      node->erase(leaf);
      return;
  }
}

}  // namespace

Override parse_override(const std::string& text, int index) {
  Override o;
  o.text = text;
  o.index = index;
  const Location loc{kCommandLine, 1, index};
  const auto fail = [&](const std::string& key, const std::string& msg) {
    throw ConfigError(Diagnostic{loc, "", shown(key), "override '" + shown(text) + "': " + msg});
  };
  // Bytes that are not UTF-8 would reach messages as they are, and yaml-cpp reads a value that
  // starts with FF FE as UTF-16 (the value vanishes). Shown escaped, as they cannot be printed.
  if (const std::size_t bad = first_bad_byte(text); bad != std::string::npos) {
    std::string escaped;
    char hex[8];
    for (const char ch : text) {
      const auto c = static_cast<unsigned char>(ch);
      std::snprintf(hex, sizeof hex, "\\x%02X", c);
      escaped += c < 0x20 || c >= 0x80 ? std::string(hex) : std::string(1, ch);
    }
    std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned char>(text[bad]));
    throw ConfigError(Diagnostic{loc, "", "",
                                 "override '" + shown(escaped) + "': " +
                                     (text[bad] == 0 ? std::string("NUL byte") : "invalid UTF-8 byte " + std::string(hex)) +
                                     " at byte " + std::to_string(bad + 1) + " (overrides must be UTF-8 text)"});
  }
  std::string s = text;
  if (s.rfind("++", 0) == 0) {
    o.op = Override::Op::AddOrSet;
    s = s.substr(2);
  } else if (s.rfind('+', 0) == 0) {
    o.op = Override::Op::Add;
    s = s.substr(1);
  } else if (s.rfind('~', 0) == 0) {
    o.op = Override::Op::Delete;
    s = s.substr(1);
  }
  if (!s.empty() && (s[0] == '+' || s[0] == '~'))
    fail("", "one prefix at most: expected key=value, +key=value, ++key=value or ~key");
  const std::size_t eq = s.find('=');
  const std::string key = s.substr(0, eq);
  if (eq == std::string::npos && o.op != Override::Op::Delete) fail("", "expected key=value");
  o.path = split_path(key);
  for (const auto& p : o.path)
    if (p.empty()) fail(key, "empty key element");
  // Includes are read before any override applies: an override of them would be ignored.
  if (o.path[0] == "include")
    fail("include", "includes cannot be changed on the command line (they are read before overrides "
                    "apply); name the file with a variable (include: \"${name}.yaml\") and set that "
                    "(vars.name=...)");
  const auto& top = pipeline_top_level_keys();
  const bool shorthand = std::find(top.begin(), top.end(), o.path[0]) == top.end();
  if (shorthand) o.path.insert(o.path.begin(), "stages");  // stage-name shorthand
  if (eq == std::string::npos) {
    o.value = ConfigNode::null(loc);
  } else {
    const std::string v = s.substr(eq + 1);
    if (v.empty()) {
      o.value = ConfigNode::scalar("", loc, true);
    } else {
      ConfigNode parsed;
      try {
        parsed = parse_yaml(v, kCommandLine);
      } catch (const ConfigError& e) {
        // Located within the value by parse_yaml; the override itself is located by its index.
        const Diagnostic& d = e.diagnostics().front();
        fail(key, d.message + (d.where.column > 0 ? " (at column " + std::to_string(d.where.column) + " of the value)" : ""));
      }
      // Every node of an override value points at the argument.
      std::vector<ConfigNode*> todo{&parsed};
      while (!todo.empty()) {
        ConfigNode* n = todo.back();
        todo.pop_back();
        n->set_location(loc);
        for (auto& i : n->items()) todo.push_back(&i);
        for (auto& e : n->entries()) {
          e.key_location = loc;
          todo.push_back(&e.value);
        }
      }
      o.value = std::move(parsed);
    }
  }
  // A lone name that is no top-level key names a stage, whose value is a mapping: a misspelt
  // top-level key (descripton=x) is far likelier than a stage set to a scalar.
  if (shorthand && o.path.size() == 2 && o.op != Override::Op::Delete && !o.value.is_map()) {
    const std::string close = closest_match(o.path[1], top);
    if (!close.empty())
      fail(key, "unknown top-level key '" + shown(o.path[1]) + "' (did you mean '" + close +
                    "'?); a name that is not a top-level key is a stage, set to a mapping {type, params, inputs}");
  }
  return o;
}

namespace {

// A stage deleted on the command line (~name) that another stage still reads from: named at the
// override (the graph alone would report an unknown stage at the reading input in the file).
void check_deleted_stages(const ConfigNode& root, const std::vector<Override>& overrides) {
  const ConfigNode* stages = root.find("stages");
  if (!stages || !stages->is_map()) return;
  std::vector<Diagnostic> errors;
  for (const auto& o : overrides) {
    if (o.op != Override::Op::Delete || o.path.size() != 2 || o.path[0] != "stages") continue;
    const std::string& gone = o.path[1];
    if (stages->find(gone)) continue;  // added again by a later override
    for (const auto& st : stages->entries()) {
      const ConfigNode* ins = st.value.is_map() ? st.value.find("inputs") : nullptr;
      if (!ins || !ins->is_map()) continue;
      for (const auto& in : ins->entries()) {
        const ConfigNode* from = in.value.is_map() ? in.value.find("from") : &in.value;
        if (!from || !from->is_scalar() || from->text().rfind(gone + ".", 0) != 0) continue;
        errors.push_back(override_error(
            o, "deletes stage '" + gone + "', but stage '" + st.key + "' reads its input '" + in.key +
                   "' from '" + shown(from->text()) + "' (" + from->location().str() +
                   "); delete or reconnect that input too"));
      }
    }
  }
  if (!errors.empty()) throw ConfigError(errors);
}

}  // namespace

ConfigNode load_pipeline(const fs::path& file, const std::vector<std::string>& overrides) {
  std::vector<Override> parsed;
  std::vector<Diagnostic> errors;
  for (std::size_t i = 0; i < overrides.size(); ++i) {
    try {
      parsed.push_back(parse_override(overrides[i], static_cast<int>(i) + 1));
    } catch (const ConfigError& e) {
      errors.insert(errors.end(), e.diagnostics().begin(), e.diagnostics().end());
    }
  }
  if (!errors.empty()) throw ConfigError(errors);

  IncludeContext ctx;
  std::error_code ec;
  ctx.pipeline_dir = fs::absolute(file, ec).parent_path();

  // Variables of the root file (with their overrides) already serve in include paths.
  ConfigNode root_vars = ConfigNode::map({});
  ConfigNode root = load_yaml_file(file);  // parsed once (a big file is not cached)
  {
    if (root.is_map()) {
      if (const ConfigNode* v = root.find("vars")) {
        if (!v->is_map() && !v->is_null())
          throw ConfigError(Diagnostic{v->location(), "", "vars",
                                       std::string("expected a mapping of variables, got ") +
                                           v->kind_name()});
        if (v->is_map()) root_vars = *v;
      }
    }
    ConfigNode holder = ConfigNode::map({});
    holder.set("vars", root_vars);
    // A variable that only an included file defines is overridden (and checked) after the
    // includes are merged below; here only the root file's own variables matter.
    for (const auto& o : parsed) {
      if (o.path[0] != "vars" || o.path.size() < 2) continue;
      const bool adds = o.op == Override::Op::Add || o.op == Override::Op::AddOrSet;
      if (adds || root_vars.find(o.path[1])) apply_override(holder, o);
    }
    root_vars = *holder.find("vars");
  }
  ctx.vars = &root_vars;
  ctx.overrides = &parsed;

  ConfigNode merged = load_with_includes(file, ctx, {}, "", &root);
  for (const auto& o : parsed) apply_override(merged, o);

  ConfigNode vars = ConfigNode::map({});
  if (const ConfigNode* v = merged.find("vars")) {
    if (!v->is_map() && !v->is_null())
      throw ConfigError(Diagnostic{v->location(), "", "vars", "expected a mapping of variables"});
    if (v->is_map()) vars = *v;
  }
  ctx.vars = &vars;
  std::size_t copied = 0;
  for (auto& e : merged.entries())
    if (e.key != "vars") substitute_tree(e.value, ctx, copied);
  check_deleted_stages(merged, parsed);
  return merged;
}

}  // namespace augplan
