#include "layouts.hpp"

#include "statistics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace augplan::sweep {
namespace {

const char* const kNone = "—";

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// "++vars.sensor" and "sensor" name the same thing.
std::string normalised(std::string k) {
  while (!k.empty() && k.front() == '+') k.erase(0, 1);
  if (k.rfind("vars.", 0) == 0) k.erase(0, 5);
  return k;
}

std::string unquoted(std::string v) {
  if (v.size() >= 2 && (v.front() == '\'' || v.front() == '"') && v.back() == v.front()) v = v.substr(1, v.size() - 2);
  return v;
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

// What kind of record the layout reads.
bool is_planning_record(const CollectedRow& r) {
  const auto mode = label(r, "mode");
  return r.values.count("success") && mode && (*mode == "online" || *mode == "trajectory" || *mode == "path");
}
bool is_map_record(const CollectedRow& r) {
  return r.values.count("fp_rate") && r.values.count("fn_rate") && r.values.count("coverage");
}

// The stage whose records the layout uses: the given one, or the only one with such records.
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

// The values of `key` in grid order (an axis) or in order of appearance; cells without a value
// of the key get "(all)".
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

// One judged trial of the planning layouts.
struct Trial {
  const Cell* cell = nullptr;
  std::string goal;  // goal_id ("" for a failed cell without a record)
  bool success = false;
  std::string failure;  // the record's `failure` label ("" when it has none); "run_failed" for a failed cell without a record
  std::optional<double> path_length, relative_length, time_s, collision_world;
};

// Records of the stage, plus one unsuccessful trial per failed cell that wrote none of them
// (a crash or timeout of the run is a failed trial, not a missing one).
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

/// The first two lines of a Markdown table: a column per row key (short names), then the
/// right-aligned metric columns.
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

// "ok/n - rate% [lo–hi %]": successes of n judged trials with the 95 % Wilson score interval
// (statistics.hpp); "—" without trials.
std::string success_entry(int ok, int n) {
  if (!n) return kNone;
  const Interval w = wilson_interval(ok, n);
  return std::to_string(ok) + "/" + std::to_string(n) + " - " + fmt("%.0f%%", 100.0 * ok / n) + " [" +
         fmt("%.0f", 100.0 * w.lo) + "–" + fmt("%.0f", 100.0 * w.hi) + " %]";
}

// "rate [lo–hi]": a rate in percent with its 95 % Wilson score interval (rounded to whole points).
std::string rate_with_interval(std::size_t k, std::size_t n) {
  const Interval w = wilson_interval(static_cast<int>(k), static_cast<int>(n));
  return fmt("%.1f", 100.0 * k / n) + " [" + fmt("%.0f", 100.0 * w.lo) + "–" + fmt("%.0f", 100.0 * w.hi) + "]";
}

// The leading Markdown cells of a table row: one per row key of a key_of() string.
std::string row_cells(const std::string& row) {
  std::string out = "|";
  std::istringstream parts(row);
  std::string part;
  while (std::getline(parts, part, '\x1f')) out += " " + part + " |";
  return out;
}

std::string online_table(const Collected& c, const LayoutOptions& o) {
  const std::string stage = pick_stage(c, o.stage, true);
  int failed_without = 0;
  const std::vector<Trial> trials = planning_trials(c, stage, failed_without);
  const std::vector<std::string>& rk = o.row_keys;
  const auto is_row_key = [&](const std::string& key) {
    bool is_row = false;
    for (const auto& k : rk) is_row |= normalised(k) == normalised(key);
    return is_row;
  };
  // A trial is identified by everything but the row keys: the other swept values, the trial
  // index and the goal. Commonly successful = successful for every row value of the sweep.
  std::vector<std::string> other_keys;
  for (const auto& a : c.spec.grid.axes)
    if (!is_row_key(a.key)) other_keys.push_back(a.key);
  // The run a trial belongs to (other swept values and trial index), and the trial (run + goal).
  const auto run_id = [&](const Trial& t) { return key_of(c, *t.cell, other_keys) + std::to_string(t.cell->trial) + '\x1f'; };
  const auto trial_id = [&](const Trial& t) { return run_id(t) + t.goal; };
  std::vector<std::string> rows;
  std::set<std::string> row_seen;
  for (const auto& cell : c.cells)
    if (row_seen.insert(key_of(c, cell, rk)).second) rows.push_back(key_of(c, cell, rk));
  std::map<std::string, std::set<std::string>> successes;  // trial id -> rows successful
  for (const auto& t : trials)
    if (t.success) successes[trial_id(t)].insert(key_of(c, *t.cell, rk));
  std::set<std::string> common;
  for (const auto& [id, r] : successes)
    if (r.size() == rows.size()) common.insert(id);

  std::ostringstream out;
  out << header(c, "Online planning (Table II, simulation)", stage);
  out << table_head(rk, {"Success (# - rate)", "Path (abs - rel)", "Time"});
  for (const auto& row : rows) {
    int n = 0, ok = 0;
    std::vector<double> len, rel, time;
    for (const auto& t : trials) {
      if (key_of(c, *t.cell, rk) != row) continue;
      ++n;
      ok += t.success;
      if (t.success && common.count(trial_id(t))) {
        if (t.path_length) len.push_back(*t.path_length);
        if (t.relative_length) rel.push_back(*t.relative_length);
        if (t.time_s) time.push_back(*t.time_s);
      }
    }
    out << row_cells(row);
    out << " " << success_entry(ok, n);
    out << " | " << (len.empty() ? kNone : fmt("%.2f m", mean(len)) + " - " + (rel.empty() ? kNone : fmt("%.2f·d", mean(rel))));
    out << " | " << (time.empty() ? kNone : fmt("%.2f s", mean(time))) << " |\n";
  }
  out << "\nPath (mean length; relative to the straight start-goal distance d) and time are means over the "
      << common.size() << (common.size() == 1 ? " trial" : " trials")
      << " successful with every " << (rk.size() == 1 ? short_key(rk[0]) : "row")
      << " (commonly successful; a trial = the same other swept values, trial index and goal).";
  if (failed_without) out << " " << failed_without << " failed cells without a record count as unsuccessful trials.";
  out << "\n\nSuccess: successful / judged trials - rate [95 % Wilson score interval].\n";

  // Paired comparison with the ground-truth row: on the trials both rows judged, McNemar's exact
  // test of the discordant pairs. Only for one row key (with several, "the ground-truth row" is
  // not one row).
  const std::string reference = "ground_truth";
  const std::string ref_row = reference + '\x1f';
  if (rk.size() == 1 && row_seen.count(ref_row) && rows.size() > 1) {
    // Per row: trial id -> successful (when any of its records is), and the runs that failed
    // without a record: every goal of such a run counts as unsuccessful for the pairing.
    struct Outcomes {
      std::map<std::string, bool> success;
      std::set<std::string> crashed_runs;
    };
    std::map<std::string, Outcomes> by_row;
    for (const auto& t : trials) {
      Outcomes& oc = by_row[key_of(c, *t.cell, rk)];
      oc.success[trial_id(t)] |= t.success;
      if (t.failure == "run_failed" && t.goal.empty()) oc.crashed_runs.insert(run_id(t));
    }
    const auto outcome = [&](const std::string& row, const std::string& id) -> std::optional<bool> {
      const Outcomes& oc = by_row[row];
      if (const auto it = oc.success.find(id); it != oc.success.end()) return it->second;
      if (oc.crashed_runs.count(id.substr(0, id.rfind('\x1f') + 1))) return false;
      return std::nullopt;
    };
    out << "\n## Paired with " << reference << "\n\n"
        << table_head(rk, {"common trials", "both ok", "only " + reference, "only row", "difference (points)", "McNemar p"});
    for (const auto& row : rows) {
      if (row == ref_row) continue;
      std::set<std::string> ids;
      for (const auto& r : {ref_row, row})
        for (const auto& [id, s] : by_row[r].success) ids.insert(id);
      int n = 0, both = 0, b = 0, cc = 0;
      for (const auto& id : ids) {
        const auto x = outcome(ref_row, id), y = outcome(row, id);
        if (!x || !y) continue;
        ++n;
        both += *x && *y;
        b += *x && !*y;
        cc += !*x && *y;
      }
      out << row_cells(row) << " " << n << " | " << both << " | " << b << " | " << cc << " | "
          << (n ? fmt("%+.1f", 100.0 * (cc - b) / n) : kNone) << " | " << (n ? fmt("%.3g", mcnemar_exact_p(b, cc)) : kNone)
          << " |\n";
    }
    out << "\nCommon trials: judged for both rows (same trial as above; every goal of a run that failed without a "
           "record counts as unsuccessful). Difference: success rate of the row minus that of "
        << reference << " on the common trials, in percentage points. McNemar p: two-sided exact McNemar test "
           "(binomial test of the discordant pairs, only " << reference << " against only row).\n";
  }

  // Why the unsuccessful trials failed: the records' `failure` labels.
  std::set<std::string> causes;
  std::map<std::string, std::map<std::string, int>> cause_count;  // row -> cause -> trials
  std::map<std::string, int> unsuccessful;
  for (const auto& t : trials) {
    if (t.success) continue;
    const std::string cause = t.failure.empty() ? "(no label)" : t.failure;
    const std::string row = key_of(c, *t.cell, rk);
    causes.insert(cause);
    ++cause_count[row][cause];
    ++unsuccessful[row];
  }
  out << "\n## Failure causes\n\n";
  if (causes.empty()) {
    out << "No unsuccessful trials.\n";
  } else {
    std::vector<std::string> cols{"unsuccessful"};
    cols.insert(cols.end(), causes.begin(), causes.end());
    out << table_head(rk, cols);
    for (const auto& row : rows) {
      out << row_cells(row) << " " << unsuccessful[row] << " |";
      for (const auto& cause : causes) out << " " << cause_count[row][cause] << " |";
      out << "\n";
    }
    out << "\nUnsuccessful trials by the record's `failure` label; run_failed: a failed cell without a record.\n";
  }

  // Per family of generated worlds, when the sweep varies it (and it is not a row key).
  const auto family = std::find_if(c.spec.grid.axes.begin(), c.spec.grid.axes.end(),
                                   [](const Axis& a) { return normalised(a.key) == "family"; });
  if (family != c.spec.grid.axes.end() && !is_row_key(family->key)) {
    out << "\n## Per " << short_key(family->key) << "\n";
    for (const auto& fv : key_values(c, family->key)) {
      out << "\n### " << short_key(family->key) << " " << fv << "\n\n" << table_head(rk, {"Success (# - rate)"});
      for (const auto& row : rows) {
        int n = 0, ok = 0;
        for (const auto& t : trials)
          if (key_of(c, *t.cell, rk) == row && cell_value(c, *t.cell, family->key).value_or("(all)") == fv) {
            ++n;
            ok += t.success;
          }
        out << row_cells(row) << " " << success_entry(ok, n) << " |\n";
      }
    }
  }
  return out.str();
}

std::string global_table(const Collected& c, const LayoutOptions& o) {
  const std::string stage = pick_stage(c, o.stage, true);
  int failed_without = 0;
  const std::vector<Trial> trials = planning_trials(c, stage, failed_without);
  const std::vector<std::string>& rk = o.row_keys;
  const std::vector<std::string> tables = key_values(c, o.table_key), cols = key_values(c, o.col_key);
  // Row combinations in grid order.
  std::vector<const Cell*> row_cells;
  std::set<std::string> row_seen;
  for (const auto& cell : c.cells)
    if (row_seen.insert(key_of(c, cell, rk)).second) row_cells.push_back(&cell);
  const bool any_collision =
      std::any_of(trials.begin(), trials.end(), [](const Trial& t) { return t.collision_world.has_value(); });

  std::ostringstream out;
  out << header(c, "Global planning (Table II, real world experiment)", stage);
  out << "S: success [%], C: failure due to collision with the ground truth (collision_world; "
         "collision_map for a judge that has only the ground-truth map) [%], each with its 95 % Wilson score "
         "interval [lo–hi %], L: mean path length of the successes [m].\n";
  std::size_t min_n = SIZE_MAX, max_n = 0;
  for (const auto& table : tables) {
    std::vector<std::string> metrics;
    for (const auto& col : cols) metrics.push_back(short_key(o.col_key) + " = " + col + " (S / C / L)");
    out << "\n## " << short_key(o.table_key) << " " << table << "\n\n" << table_head(rk, metrics);
    for (const Cell* rc : row_cells) {
      const std::string row = key_of(c, *rc, rk);
      out << "|";
      for (const auto& k : rk) out << " " << cell_value(c, *rc, k).value_or("(all)") << " |";
      for (const auto& col : cols) {
        std::size_t n = 0, ok = 0, hit = 0;
        std::vector<double> len;
        for (const auto& t : trials) {
          if (cell_value(c, *t.cell, o.table_key).value_or("(all)") != table ||
              cell_value(c, *t.cell, o.col_key).value_or("(all)") != col || key_of(c, *t.cell, rk) != row)
            continue;
          ++n;
          ok += t.success;
          hit += t.collision_world.value_or(0) > 0.5;
          if (t.success && t.path_length) len.push_back(*t.path_length);
        }
        if (!n) {
          out << " " << kNone << " |";
          continue;
        }
        min_n = std::min(min_n, n);
        max_n = std::max(max_n, n);
        out << " " << rate_with_interval(ok, n) << " / " << (any_collision ? rate_with_interval(hit, n) : kNone)
            << " / " << (len.empty() ? kNone : fmt("%.1f", mean(len))) << " |";
      }
      out << "\n";
    }
  }
  // Paired with the first sensor (the study's ground truth, e.g. lidar): every sensor of an entry
  // is judged on the same random trials (common seeds), so its difference to the reference is
  // measured on trial pairs — the McNemar test on the discordant ones.
  const auto sensor_axis = std::find_if(c.spec.grid.axes.begin(), c.spec.grid.axes.end(),
                                        [](const Axis& a) { return normalised(a.key) == "sensor"; });
  if (sensor_axis != c.spec.grid.axes.end() && sensor_axis->values.size() > 1 && !trials.empty()) {
    const std::string sensor_key = sensor_axis->key, reference = sensor_axis->values.front();
    // success by (table, col, row with the sensor replaced, trial index, goal) per sensor
    std::map<std::string, std::map<std::string, bool>> by_sensor;
    for (const auto& t : trials) {
      std::string id = cell_value(c, *t.cell, o.table_key).value_or("(all)") + '\x1f' +
                       cell_value(c, *t.cell, o.col_key).value_or("(all)") + '\x1f';
      for (const auto& k : rk)
        if (k != sensor_key) id += cell_value(c, *t.cell, k).value_or("(all)") + '\x1f';
      id += std::to_string(t.cell->trial) + '\x1f' + t.goal;
      by_sensor[cell_value(c, *t.cell, sensor_key).value_or("(all)")][id] = t.success;
    }
    out << "\n## Paired with " << reference << "\n\nSuccess of the row minus that of " << reference
        << " on the same trials, in points (two-sided exact McNemar p; common trials).\n";
    for (const auto& table : tables) {
      std::vector<std::string> metrics;
      for (const auto& col : cols) metrics.push_back(short_key(o.col_key) + " = " + col);
      out << "\n### " << short_key(o.table_key) << " " << table << "\n\n" << table_head(rk, metrics);
      for (const Cell* rcell : row_cells) {
        const std::string sensor = cell_value(c, *rcell, sensor_key).value_or("(all)");
        if (sensor == reference) continue;
        out << "|";
        for (const auto& k : rk) out << " " << cell_value(c, *rcell, k).value_or("(all)") << " |";
        for (const auto& col : cols) {
          std::string prefix = table + '\x1f' + col + '\x1f';
          for (const auto& k : rk)
            if (k != sensor_key) prefix += cell_value(c, *rcell, k).value_or("(all)") + '\x1f';
          int n = 0, only_ref = 0, only_row = 0;
          for (const auto& [id, ok] : by_sensor[sensor]) {
            if (id.compare(0, prefix.size(), prefix) != 0) continue;
            const auto ref = by_sensor[reference].find(id);
            if (ref == by_sensor[reference].end()) continue;
            ++n;
            only_ref += ref->second && !ok;
            only_row += !ref->second && ok;
          }
          if (!n) out << " " << kNone << " |";
          else
            out << " " << fmt("%+.1f", 100.0 * (only_row - only_ref) / n) << " (p " << fmt("%.2g", mcnemar_exact_p(only_ref, only_row))
                << "; " << n << ") |";
        }
        out << "\n";
      }
    }
  }
  out << "\n";
  if (max_n) out << "Trials per entry: " << (min_n == max_n ? std::to_string(min_n) : std::to_string(min_n) + "–" + std::to_string(max_n)) << ".";
  else out << "No trials yet.";
  if (failed_without) out << " " << failed_without << " failed cells without a record count as unsuccessful trials.";
  out << "\n";
  return out.str();
}

std::string map_quality_table(const Collected& c, const LayoutOptions& o) {
  const std::string stage = pick_stage(c, o.stage, false);
  // Per cell: the final (summary) evaluation, else its newest one.
  std::map<int, const CollectedRow*> final_of;
  for (const auto& r : c.rows) {
    if (r.stage != stage || !is_map_record(r)) continue;
    const CollectedRow*& f = final_of[r.cell->index];
    if (!f || !f->summary) f = &r;
  }
  const std::vector<std::string>& rk = o.row_keys;
  std::vector<const Cell*> row_cells;
  std::set<std::string> row_seen;
  for (const auto& cell : c.cells)
    if (row_seen.insert(key_of(c, cell, rk)).second) row_cells.push_back(&cell);

  std::ostringstream out;
  out << header(c, "Map quality (Table III)", stage);
  out << table_head(rk, {"False Pos.", "False Neg.", "Coverage", "RMSE", "maps"});
  for (const Cell* rc : row_cells) {
    const std::string row = key_of(c, *rc, rk);
    std::map<std::string, std::vector<double>> v;
    int maps = 0;
    for (const auto& [index, r] : final_of) {
      if (key_of(c, *r->cell, rk) != row) continue;
      ++maps;
      for (const char* k : {"fp_rate", "fn_rate", "coverage", "rmse"})
        if (const auto x = value(*r, k)) v[k].push_back(*x);
    }
    const auto pct = [&](const char* k) { return v[k].empty() ? std::string(kNone) : fmt("%.3g%%", 100.0 * mean(v[k])); };
    out << "|";
    for (const auto& k : rk) out << " " << cell_value(c, *rc, k).value_or("(all)") << " |";
    out << " " << pct("fp_rate") << " | " << pct("fn_rate") << " | " << pct("coverage") << " | "
        << (v["rmse"].empty() ? std::string(kNone) : fmt("%.1f mm", 1000.0 * mean(v["rmse"]))) << " | " << maps << " |\n";
  }
  out << "\nEach entry: mean over the maps (cells) of the final evaluation of each run.\n";
  return out.str();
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
