// augplan collect — a sweep folder's results as one long table, grouped statistics and plots.
// Works on partial results: missing and failed cells are listed, never fatal.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sweep_dir.hpp"

namespace augplan::sweep {

/// One metrics record of one cell.
struct CollectedRow {
  const Cell* cell = nullptr;
  std::string status;  // the cell's: done / failed
  std::string stage;
  long long tick = 0;
  double time = 0;     // simulated s
  bool summary = false;
  std::map<std::string, std::optional<double>> values;  // null in the file (NaN/inf) -> nullopt
  std::map<std::string, std::string> labels;
};

struct Collected {
  std::filesystem::path dir;
  SweepSpec spec;
  std::vector<Cell> cells;
  std::vector<CollectedRow> rows;          // cell order, then record order
  std::vector<std::string> metric_names;   // in order of first appearance
  std::vector<std::string> label_names;
  std::map<int, std::string> cell_status;  // index -> done / failed / missing
  std::vector<std::string> problems;       // unreadable metrics files etc.
};

/// Reads DIR/sweep.json, cells.jsonl and every cell's metrics.json (DONE or FAILED cells).
/// `summary_only`: keep only end-of-run summary records.
Collected collect(const std::filesystem::path& dir, bool summary_only);

/// The long CSV: cell, trial, seed, each swept key, status, stage, tick, time, summary, every
/// metric value, every label (a label named like another column is written as label.<name>).
std::string to_csv(const Collected& c);

/// Statistics of one group of cells sharing the swept keys' values.
struct Group {
  std::vector<std::string> values;  // one per axis
  int done = 0, failed = 0, missing = 0;
  std::map<std::string, std::vector<double>> samples;  // metric -> finite values of every record
};
/// Groups in expansion order (trials of one grid point form one group).
std::vector<Group> group_rows(const Collected& c);

struct Stats {
  double mean = 0, std = 0;  // std: sample standard deviation (n-1); 0 for n < 2
  std::size_t n = 0;
};
Stats stats_of(const std::vector<double>& v);

/// Markdown: header, cells done/failed/missing, one table row per group with "mean ± std (n)"
/// per metric (`metrics` empty = all) and the success rate when a `success` metric exists, then
/// the failed and missing cells.
std::string to_markdown(const Collected& c, const std::vector<std::string>& metrics);

/// "a=1, b=x" for a group (or "all" without axes).
std::string group_label(const Collected& c, const Group& g);

}  // namespace augplan::sweep
