#include "layouts.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "layouts_common.hpp"
#include "statistics.hpp"

namespace augplan::sweep {

namespace layout_detail {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string normalised(std::string k) {
  while (!k.empty() && k.front() == '+') k.erase(0, 1);
  if (k.rfind("vars.", 0) == 0) k.erase(0, 5);
  return k;
}

std::string short_key(const std::string& k) {
  const std::string n = normalised(k);
  const auto dot = n.rfind('.');
  return dot == std::string::npos ? n : n.substr(dot + 1);
}

std::optional<double> value(const CollectedRow& r, const std::string& k) {
  const auto it = r.values.find(k);
  if (it == r.values.end() || !it->second || !std::isfinite(*it->second)) return std::nullopt;
  return it->second;
}

std::optional<std::string> label(const CollectedRow& r, const std::string& k) {
  const auto it = r.labels.find(k);
  return it == r.labels.end() ? std::nullopt : std::optional<std::string>(it->second);
}

bool is_planning_record(const CollectedRow& r) {
  const auto mode = label(r, "mode");
  return r.values.count("success") && mode && (*mode == "online" || *mode == "trajectory" || *mode == "path");
}
bool is_map_record(const CollectedRow& r) {
  return r.values.count("fp_rate") && r.values.count("fn_rate") && r.values.count("coverage");
}

std::string pick_stage(const Collected& c, const std::string& given, bool planning) {
  if (!given.empty()) return given;
  std::set<std::string> stages;
  for (const auto& r : c.rows)
    if (planning ? is_planning_record(r) : is_map_record(r)) stages.insert(r.stage);
  if (stages.size() > 1) {
    std::string names;
    for (const auto& s : stages) names += (names.empty() ? "" : ", ") + s;
    throw std::invalid_argument(std::string("several stages write ") + (planning ? "eval.planning" : "eval.map") +
                                " records (" + names + "): choose one with --stage");
  }
  return stages.empty() ? std::string() : *stages.begin();
}

std::vector<std::string> key_values(const Collected& c, const std::string& key) {
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (const auto& cell : c.cells) {
    const std::string v = cell_value(c, cell, key).value_or("(all)");
    if (seen.insert(v).second) out.push_back(v);
  }
  return out;
}

std::string key_of(const Collected& c, const Cell& cell, const std::vector<std::string>& keys) {
  std::string s;
  for (const auto& k : keys) s += cell_value(c, cell, k).value_or("(all)") + '\x1f';
  return s;
}

std::vector<Trial> planning_trials(const Collected& c, const std::string& stage, int& failed_without_record) {
  std::vector<Trial> out;
  std::set<int> with_record;
  for (const auto& r : c.rows) {
    if (r.stage != stage || !is_planning_record(r)) continue;
    Trial t;
    t.cell = r.cell;
    t.goal = fmt("%.0f", value(r, "goal_id").value_or(0));
    t.success = value(r, "success").value_or(0) > 0.5;
    t.failure = label(r, "failure").value_or("");
    t.path_length = value(r, "path_length");
    t.relative_length = value(r, "relative_length");
    t.time_s = value(r, "time_s");
    t.collision_world = value(r, "collision_world");
    t.closest_material = label(r, "closest_material").value_or("");
    t.closest_map_distance = value(r, "closest_map_distance");
    t.min_clearance_world = value(r, "min_clearance_world");
    t.passing_clearance = value(r, "passing_clearance");
    t.passing_map_distance = value(r, "passing_map_distance");
    // A judge without the world checks against the ground-truth map (the paper's LiDAR map).
    if (!t.collision_world) t.collision_world = value(r, "collision_map");
    out.push_back(t);
    with_record.insert(r.cell->index);
  }
  failed_without_record = 0;
  for (const auto& cell : c.cells)
    if (c.cell_status.at(cell.index) == "failed" && !with_record.count(cell.index)) {
      Trial t;
      t.cell = &cell;
      t.failure = "run_failed";
      out.push_back(t);
      ++failed_without_record;
    }
  return out;
}

std::string table_head(const std::vector<std::string>& row_keys, const std::vector<std::string>& metrics) {
  std::ostringstream o;
  o << "|";
  for (const auto& k : row_keys) o << " " << short_key(k) << " |";
  for (const auto& m : metrics) o << " " << m << " |";
  o << "\n|";
  for (std::size_t i = 0; i < row_keys.size(); ++i) o << " --- |";
  for (std::size_t i = 0; i < metrics.size(); ++i) o << " ---: |";
  o << "\n";
  return o.str();
}

std::string header(const Collected& c, const std::string& title, const std::string& stage) {
  std::map<std::string, int> n;
  for (const auto& [i, s] : c.cell_status) ++n[s];
  std::ostringstream o;
  o << "# " << title << "\n\n"
    << "Sweep `" << c.dir.string() << "`, pipeline `" << c.spec.grid.pipeline.filename().string() << "`: "
    << c.cells.size() << " cells, " << n["done"] << " done, " << n["failed"] << " failed, " << n["missing"]
    << " missing. Records of stage `" << (stage.empty() ? "(none found)" : stage) << "`.\n\n";
  return o.str();
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

std::string success_entry(int ok, int n) {
  if (!n) return kNone;
  const Interval w = wilson_interval(ok, n);
  return std::to_string(ok) + "/" + std::to_string(n) + " - " + fmt("%.0f%%", 100.0 * ok / n) + " [" +
         fmt("%.0f", 100.0 * w.lo) + "–" + fmt("%.0f", 100.0 * w.hi) + " %]";
}

std::string rate_with_interval(std::size_t k, std::size_t n) {
  const Interval w = wilson_interval(static_cast<int>(k), static_cast<int>(n));
  return fmt("%.1f", 100.0 * k / n) + " [" + fmt("%.0f", 100.0 * w.lo) + "–" + fmt("%.0f", 100.0 * w.hi) + "]";
}

std::string row_cells(const std::string& row) {
  std::string out = "|";
  std::istringstream parts(row);
  std::string part;
  while (std::getline(parts, part, '\x1f')) out += " " + part + " |";
  return out;
}

}  // namespace layout_detail

using namespace layout_detail;

namespace {

std::string unquoted(std::string v) {
  if (v.size() >= 2 && (v.front() == '\'' || v.front() == '"') && v.back() == v.front()) v = v.substr(1, v.size() - 2);
  return v;
}

}  // namespace

const std::vector<std::string>& layout_names() {
  static const std::vector<std::string> names{"online", "global", "map_quality"};
  return names;
}

LayoutOptions layout_defaults(const std::string& layout, LayoutOptions o) {
  if (layout == "online" || layout == "map_quality") {
    if (o.row_keys.empty()) o.row_keys = {"vars.sensor"};
  } else if (layout == "global") {
    if (o.row_keys.empty()) o.row_keys = {"vars.sensor", "vars.planner"};
    if (o.col_key.empty()) o.col_key = "vars.radius";
    if (o.table_key.empty()) o.table_key = "vars.pair";
  } else {
    throw std::invalid_argument("unknown layout '" + layout + "' (online, global, map_quality)");
  }
  return o;
}

std::optional<std::string> cell_value(const Collected& c, const Cell& cell, const std::string& key) {
  const std::string k = normalised(key);
  for (std::size_t a = 0; a < c.spec.grid.axes.size() && a < cell.values.size(); ++a)
    if (normalised(c.spec.grid.axes[a].key) == k) return unquoted(cell.values[a]);
  for (const auto& f : c.spec.grid.fixed) {
    const auto eq = f.find('=');
    if (eq != std::string::npos && normalised(f.substr(0, eq)) == k) return unquoted(f.substr(eq + 1));
  }
  return std::nullopt;
}

std::string layout_table(const Collected& c, const std::string& layout, const LayoutOptions& options) {
  const LayoutOptions o = layout_defaults(layout, options);
  if (layout == "online") return online_table(c, o);
  if (layout == "global") return global_table(c, o);
  return map_quality_table(c, o);
}

}  // namespace augplan::sweep
