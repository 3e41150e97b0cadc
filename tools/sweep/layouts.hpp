// augplan collect — Markdown tables in the paper's layouts (Fehr, Taubner et al.):
//   online       Table II top:    per sensor "Success (# - rate) | Path (abs - rel) | Time", the
//                success as "ok/n - rate% [lo–hi %]" (95 % Wilson interval, statistics.hpp);
//                then each other row paired with the row "ground_truth" (one row key only:
//                discordant trials, difference in points, exact McNemar p), the failure labels
//                of the unsuccessful trials per row, and a success table per vars.family value
//                when that is swept and not a row key
//   global       Table II bottom: per waypoint pair, rows sensor x planner, columns radius, "S / C / L"
//   map_quality  Table III:       per sensor "False Pos. | False Neg. | Coverage | RMSE"
// Keys name a swept axis ("vars.sensor"; "sensor" matches it too) or a fixed override. Works
// on partial results: missing cells are left out, entries without data are "—".
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "collect.hpp"

namespace augplan::sweep {

struct LayoutOptions {
  std::vector<std::string> row_keys;  // empty: the layout's default (see layout_defaults)
  std::string col_key;                // global: columns (default vars.radius)
  std::string table_key;              // global: one table per value (default vars.pair)
  std::string stage;                  // records' stage; empty: detected (eval.planning / eval.map records)
};

/// The layout's names: "online", "global", "map_quality".
const std::vector<std::string>& layout_names();
/// Fills the empty keys of `o` with the layout's defaults. Throws std::invalid_argument for an
/// unknown layout name.
LayoutOptions layout_defaults(const std::string& layout, LayoutOptions o);

/// The cell's value of `key`: the swept axis of that name (a leading "vars." or "+" is optional
/// on either side), else the value of a fixed override of it, else nullopt. Surrounding quotes
/// are removed.
std::optional<std::string> cell_value(const Collected& c, const Cell& cell, const std::string& key);

/// The Markdown text of a layout (a heading, the table(s), notes on what was counted).
/// Throws std::invalid_argument when the stage cannot be detected unambiguously or the layout is unknown.
std::string layout_table(const Collected& c, const std::string& layout, const LayoutOptions& options);

}  // namespace augplan::sweep
