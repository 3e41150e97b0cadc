#include "augplan/runtime/pipeline_loader.hpp"

#include <algorithm>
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
  return Diagnostic{{kCommandLine, 1, o.index}, "", join_path(o.path),
                    "override '" + o.text + "': " + msg};
}

// ---------------------------------------------------------------- includes

struct IncludeContext {
  const ConfigNode* vars = nullptr;  // root vars (after overrides) for include paths
  const std::vector<Override>* overrides = nullptr;  // the command line's, for included files' vars
  fs::path pipeline_dir;
  std::vector<fs::path> stack;  // canonical paths being loaded, for cycle detection
};

std::string substitute_text(const std::string& text, const Location& loc,
                            const IncludeContext& ctx);
void apply_override(ConfigNode& root, const Override& o);

ConfigNode load_with_includes(const fs::path& file, IncludeContext& ctx, const Location& from) {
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
  if (!fs::exists(file, ec)) {
    if (ctx.stack.empty()) throw ConfigError(Diagnostic{{file.string(), 0, 0}, "", "", "file not found"});
    throw ConfigError(Diagnostic{from, "", "include",
                                 "include file not found: " + file.string()});
  }
  ConfigNode node = load_yaml_file(file);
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
      const fs::path rel = substitute_text(e->text(), e->location(), file_ctx);
      const fs::path target = rel.is_absolute() ? rel : file.parent_path() / rel;
      merge_into(merged, load_with_includes(target.lexically_normal(), ctx, e->location()));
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
                                 "undefined variable '${" + name + "}'" +
                                     did_you_mean(name, names) +
                                     "; define it under 'vars:' or with +vars." + name + "=..."});
  }
  return v;
}

// Expands ${...} in text (no whole-node replacement).
std::string substitute_text(const std::string& text, const Location& loc,
                            const IncludeContext& ctx) {
  std::string out;
  std::size_t i = 0;
  int guard = 0;
  std::string s = text;
  while (true) {
    out.clear();
    i = 0;
    bool changed = false;
    while (i < s.size()) {
      const std::size_t start = s.find("${", i);
      if (start == std::string::npos) {
        out += s.substr(i);
        break;
      }
      const std::size_t end = s.find('}', start);
      if (end == std::string::npos)
        throw ConfigError(Diagnostic{loc, "", "", "unterminated '${' in '" + text + "'"});
      out += s.substr(i, start - i);
      const std::string name = s.substr(start + 2, end - start - 2);
      std::string t;
      const ConfigNode* v = lookup_var(name, loc, ctx, t);
      out += v ? scalar_of(*v, loc, name) : t;
      i = end + 1;
      changed = true;
    }
    if (!changed) return out;
    s = out;
    if (++guard > 32)
      throw ConfigError(Diagnostic{loc, "", "", "variables in '" + text + "' refer to each other in a cycle"});
  }
}

void substitute_tree(ConfigNode& n, const IncludeContext& ctx, int depth = 0) {
  if (depth > 64) throw ConfigError(Diagnostic{n.location(), "", "", "variables nest too deeply (a cycle?)"});
  switch (n.kind()) {
    case ConfigNode::Kind::Scalar: {
      const std::string& t = n.text();
      if (t.find("${") == std::string::npos) return;
      // A scalar that is exactly one variable takes the variable's node (lists stay lists).
      if (t.size() > 3 && t.rfind("${", 0) == 0 && t.back() == '}' &&
          t.find("${", 2) == std::string::npos && t.find('}') == t.size() - 1) {
        std::string text;
        const ConfigNode* v = lookup_var(t.substr(2, t.size() - 3), n.location(), ctx, text);
        const Location use = n.location();
        if (v) {
          ConfigNode copy = *v;
          substitute_tree(copy, ctx, depth + 1);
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
      for (auto& i : n.items()) substitute_tree(i, ctx, depth);
      return;
    case ConfigNode::Kind::Map:
      for (auto& e : n.entries()) substitute_tree(e.value, ctx, depth);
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
  const std::size_t eq = s.find('=');
  const std::string key = s.substr(0, eq);
  const Location loc{kCommandLine, 1, index};
  if (eq == std::string::npos && o.op != Override::Op::Delete)
    throw ConfigError(Diagnostic{loc, "", "", "override '" + text + "': expected key=value"});
  o.path = split_path(key);
  for (const auto& p : o.path) {
    if (p.empty())
      throw ConfigError(Diagnostic{loc, "", key, "override '" + text + "': empty key element"});
  }
  const auto& top = pipeline_top_level_keys();
  if (std::find(top.begin(), top.end(), o.path[0]) == top.end())
    o.path.insert(o.path.begin(), "stages");  // stage-name shorthand
  if (eq == std::string::npos) {
    o.value = ConfigNode::null(loc);
  } else {
    const std::string v = s.substr(eq + 1);
    if (v.empty()) {
      o.value = ConfigNode::scalar("", loc, true);
    } else {
      ConfigNode parsed = parse_yaml(v, kCommandLine);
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
  return o;
}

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
  {
    ConfigNode root = load_yaml_file(file);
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

  ConfigNode merged = load_with_includes(file, ctx, {});
  for (const auto& o : parsed) apply_override(merged, o);

  ConfigNode vars = ConfigNode::map({});
  if (const ConfigNode* v = merged.find("vars")) {
    if (!v->is_map() && !v->is_null())
      throw ConfigError(Diagnostic{v->location(), "", "vars", "expected a mapping of variables"});
    if (v->is_map()) vars = *v;
  }
  ctx.vars = &vars;
  for (auto& e : merged.entries())
    if (e.key != "vars") substitute_tree(e.value, ctx);
  return merged;
}

}  // namespace augplan
