// Internal to augplan collect: what the layouts (layouts.cpp) share, split by table. Not installed.
//   layouts.cpp              record and key helpers, the public layout functions
//   layouts_online.cpp       online: success, commonly successful paths, pairing, causes
//   layouts_global.cpp       global: per table and column "S / C / L", pairing per sensor
//   layouts_map_quality.cpp  map_quality: means over the final evaluation of each map
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "layouts.hpp"

namespace augplan::sweep::layout_detail {

/// An entry without data.
inline constexpr const char* kNone = "—";

/// `v` formatted by the printf format `f`.
std::string fmt(const char* f, double v);
/// "++vars.sensor" and "sensor" name the same thing.
std::string normalised(std::string k);
/// The last element of a normalised key ("vars.a.b" -> "b"), for column headings.
std::string short_key(const std::string& k);
/// The record's finite value of `k`, or nullopt.
std::optional<double> value(const CollectedRow& r, const std::string& k);
/// The record's label `k`, or nullopt.
std::optional<std::string> label(const CollectedRow& r, const std::string& k);
/// What kind of record the layout reads.
bool is_planning_record(const CollectedRow& r);
bool is_map_record(const CollectedRow& r);
/// The stage whose records the layout uses: the given one, or the only one with such records.
std::string pick_stage(const Collected& c, const std::string& given, bool planning);
/// The values of `key` in grid order (an axis) or in order of appearance; cells without a value
/// of the key get "(all)".
std::vector<std::string> key_values(const Collected& c, const std::string& key);
/// The cell's values of `keys`, each followed by '\x1f' (a row identity).
std::string key_of(const Collected& c, const Cell& cell, const std::vector<std::string>& keys);

// One judged trial of the planning layouts.
struct Trial {
  const Cell* cell = nullptr;
  std::string goal;  // goal_id ("" for a failed cell without a record)
  bool success = false;
  std::string failure;  // the record's `failure` label ("" when it has none); "run_failed" for a failed cell without a record
  std::optional<double> path_length, relative_length, time_s, collision_world;
  /// eval.planning's closest approach to the world: the nearest surface's material ("" when not
  /// recorded) and the map's distance there.
  std::string closest_material;
  std::optional<double> closest_map_distance, min_clearance_world;
  std::optional<double> passing_clearance, passing_map_distance;  // online: at the nearest tick, that tick's map
};

/// Records of the stage, plus one unsuccessful trial per failed cell that wrote none of them
/// (a crash or timeout of the run is a failed trial, not a missing one).
std::vector<Trial> planning_trials(const Collected& c, const std::string& stage, int& failed_without_record);

/// The first two lines of a Markdown table: a column per row key (short names), then the
/// right-aligned metric columns.
std::string table_head(const std::vector<std::string>& row_keys, const std::vector<std::string>& metrics);
/// The layout's heading and the sweep's cell counts.
std::string header(const Collected& c, const std::string& title, const std::string& stage);
double mean(const std::vector<double>& v);
/// "ok/n - rate% [lo–hi %]": successes of n judged trials with the 95 % Wilson score interval
/// (statistics.hpp); "—" without trials.
std::string success_entry(int ok, int n);
/// "rate [lo–hi]": a rate in percent with its 95 % Wilson score interval (rounded to whole points).
std::string rate_with_interval(std::size_t k, std::size_t n);
/// The leading Markdown cells of a table row: one per row key of a key_of() string.
std::string row_cells(const std::string& row);

std::string online_table(const Collected& c, const LayoutOptions& o);
std::string global_table(const Collected& c, const LayoutOptions& o);
std::string map_quality_table(const Collected& c, const LayoutOptions& o);

}  // namespace augplan::sweep::layout_detail
