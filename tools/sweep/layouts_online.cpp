// The online layout (Table II top): success per row, path and time over the commonly
// successful trials, the pairing with ground_truth (McNemar), failure causes, per family.
#include <algorithm>
#include <map>
#include <set>
#include <sstream>

#include "layouts_common.hpp"
#include "statistics.hpp"

namespace augplan::sweep::layout_detail {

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
    if (causes.count("status_not_set"))  // eval.planning's label for PlanStatus::Unknown
      out << "status_not_set: the planner emitted a Path/Trajectory without setting its status (PlanStatus::Unknown).\n";
  }

  // Where the world collisions were: the material of the surface the vehicle came nearest, and
  // whether the map knew that surface there (its distance more than 5 cm above the true
  // clearance = the map placed the surface too far or missed it).
  std::set<std::string> materials;
  std::map<std::string, std::map<std::string, int>> by_material;  // row -> material -> collisions
  std::map<std::string, int> map_clear, map_known, passing_clear;  // row -> collisions
  bool with_passing = false;
  for (const auto& t : trials) {
    if (t.failure != "collision_world" || t.closest_material.empty()) continue;
    const std::string row = key_of(c, *t.cell, rk);
    materials.insert(t.closest_material);
    ++by_material[row][t.closest_material];
    if (t.closest_map_distance) {
      ++map_known[row];
      map_clear[row] += *t.closest_map_distance > t.min_clearance_world.value_or(0.0) + 0.05;
    }
    if (t.passing_clearance) {
      with_passing = true;
      passing_clear[row] += t.passing_map_distance && *t.passing_map_distance > *t.passing_clearance + 0.05;
    }
  }
  if (!materials.empty()) {
    out << "\n## Collisions by surface\n\n";
    std::vector<std::string> cols(materials.begin(), materials.end());
    cols.push_back("map known there");
    cols.push_back("map > true + 5 cm");
    if (with_passing) cols.push_back("passing: map > true + 5 cm");
    out << table_head(rk, cols);
    for (const auto& row : rows) {
      out << row_cells(row);
      for (const auto& m : materials) out << " " << by_material[row][m] << " |";
      out << " " << map_known[row] << " | " << map_clear[row] << " |";
      if (with_passing) out << " " << passing_clear[row] << " |";
      out << "\n";
    }
    out << "\nWorld collisions by the material of the surface nearest to the closest approach (eval.planning's "
           "`closest_material`); map known there: the judged map had a distance at that point; map > true + 5 cm: "
           "the final map's distance there exceeded the true clearance by more than 5 cm (the map placed that surface "
           "too far or missed it); passing (online trials): the same for the flown state nearest the world and the "
           "map of that tick (the map the vehicle flew on).\n";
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

}  // namespace augplan::sweep::layout_detail
