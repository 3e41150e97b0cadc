#include "collect.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

namespace augplan::sweep {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

void add_name(std::vector<std::string>& names, std::set<std::string>& seen, const std::string& n) {
  if (seen.insert(n).second) names.push_back(n);
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string short_number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

}  // namespace

namespace {

// One metrics record, checked field by field: a wrong type is an error naming the field, not
// the JSON library's "type must be number".
CollectedRow read_record(const json& r, std::size_t n) {
  const std::string at = "record " + std::to_string(n) + ": ";
  if (!r.is_object()) throw std::runtime_error(at + "expected an object {stage, tick, time, summary, values, labels}");
  auto wrong = [&](const char* key, const char* expected) {
    return std::runtime_error(at + "'" + key + "' must be " + expected + ", not " + r[key].dump());
  };
  CollectedRow row;
  if (r.contains("stage")) {
    if (!r["stage"].is_string()) throw wrong("stage", "a string");
    row.stage = r["stage"].get<std::string>();
  }
  if (r.contains("tick")) {
    if (!r["tick"].is_number_integer()) throw wrong("tick", "an integer");
    row.tick = r["tick"].get<long long>();
  }
  if (r.contains("time") && !r["time"].is_null()) {  // null: NaN
    if (!r["time"].is_number()) throw wrong("time", "a number");
    row.time = r["time"].get<double>();
  } else if (r.contains("time")) {
    row.time = std::nan("");
  }
  if (r.contains("summary")) {
    if (!r["summary"].is_boolean()) throw wrong("summary", "true or false");
    row.summary = r["summary"].get<bool>();
  }
  if (r.contains("values")) {
    if (!r["values"].is_object()) throw wrong("values", "an object of numbers");
    for (const auto& [k, v] : r["values"].items()) {
      // null in the file is NaN/inf (JSON has neither).
      if (!v.is_number() && !v.is_null())
        throw std::runtime_error(at + "value '" + k + "' must be a number or null, not " + v.dump());
      row.values[k] = v.is_number() ? std::optional<double>(v.get<double>()) : std::nullopt;
    }
  }
  if (r.contains("labels")) {
    if (!r["labels"].is_object()) throw wrong("labels", "an object");
    for (const auto& [k, v] : r["labels"].items()) row.labels[k] = v.is_string() ? v.get<std::string>() : v.dump();
  }
  return row;
}

// A cell's metrics.json as rows; std::runtime_error naming the file and the record.
std::vector<CollectedRow> read_metrics(const fs::path& m) {
  try {
    const json j = read_json_file(m);
    if (!j.is_object())
      throw std::runtime_error(m.string() + ": expected an object with a 'records' list, not " +
                               (j.is_array() ? "an array" : "a " + std::string(j.type_name())));
    if (!j.contains("records") || !j["records"].is_array())
      throw std::runtime_error(m.string() + ": 'records' must be a list, not " +
                               (j.contains("records") ? j["records"].dump() : std::string("missing")));
    std::vector<CollectedRow> rows;
    for (std::size_t n = 0; n < j["records"].size(); ++n) rows.push_back(read_record(j["records"][n], n + 1));
    return rows;
  } catch (const std::exception& e) {
    const std::string w = json_error_text(e);
    throw std::runtime_error(w.rfind(m.string(), 0) == 0 ? w : m.string() + ": " + w);
  }
}

}  // namespace

Collected collect(const fs::path& dir, bool summary_only) {
  Collected c;
  c.dir = dir;
  SweepFolder folder = read_sweep_folder(dir);
  c.spec = std::move(folder.spec);
  c.cells = std::move(folder.cells);
  std::set<std::string> metric_seen, label_seen;
  for (const auto& cell : c.cells) {
    const CellState s = cell_state(dir, cell.index);
    const std::string status = s == CellState::Done ? "done" : s == CellState::Failed ? "failed" : "missing";
    c.cell_status[cell.index] = status;
    const fs::path m = cell_dir(dir, cell.index) / "metrics.json";
    std::error_code ec;
    if (status == "missing" || !fs::exists(m, ec)) continue;
    std::vector<CollectedRow> rows;
    try {
      rows = read_metrics(m);
    } catch (const std::exception& e) {
      // A done cell's results are part of the tables: without them the tables are wrong, so this is
      // an error. A failed cell may have died while writing them: listed, never fatal.
      if (status == "done")
        throw std::runtime_error("cell " + std::to_string(cell.index) + " is DONE but its results cannot be read: " +
                                 e.what() + " (rerun it: augplan run-cell " + dir.string() + " --cell " +
                                 std::to_string(cell.index) + " --force)");
      c.problems.push_back("cell " + std::to_string(cell.index) + ": " + e.what());
      continue;
    }
    for (auto& row : rows) {
      if (summary_only && !row.summary) continue;
      row.cell = &cell;
      row.status = status;
      for (const auto& [k, v] : row.values) add_name(c.metric_names, metric_seen, k);
      for (const auto& [k, v] : row.labels) add_name(c.label_names, label_seen, k);
      c.rows.push_back(std::move(row));
    }
  }
  return c;
}

std::string to_csv(const Collected& c) {
  std::ostringstream o;
  o << "cell,trial,seed";
  for (const auto& a : c.spec.grid.axes) o << "," << csv_field(a.key);
  o << ",status,stage,tick,time,summary";
  std::set<std::string> taken(c.metric_names.begin(), c.metric_names.end());
  for (const char* fixed : {"cell", "trial", "seed", "status", "stage", "tick", "time", "summary"}) taken.insert(fixed);
  for (const auto& a : c.spec.grid.axes) taken.insert(a.key);
  for (const auto& m : c.metric_names) o << "," << csv_field(m);
  for (const auto& l : c.label_names) o << "," << csv_field(taken.count(l) ? "label." + l : l);
  o << "\n";
  for (const auto& r : c.rows) {
    o << r.cell->index << "," << r.cell->trial << "," << r.cell->seed;
    for (const auto& v : r.cell->values) o << "," << csv_field(v);
    o << "," << r.status << "," << csv_field(r.stage) << "," << r.tick << "," << number(r.time) << ","
      << (r.summary ? "true" : "false");
    for (const auto& m : c.metric_names) {
      o << ",";
      const auto it = r.values.find(m);
      if (it != r.values.end() && it->second) o << number(*it->second);
    }
    for (const auto& l : c.label_names) {
      o << ",";
      const auto it = r.labels.find(l);
      if (it != r.labels.end()) o << csv_field(it->second);
    }
    o << "\n";
  }
  return o.str();
}

std::vector<Group> group_rows(const Collected& c) {
  std::vector<Group> groups;
  std::map<std::vector<std::string>, std::size_t> at;
  for (const auto& cell : c.cells) {
    auto [it, added] = at.emplace(cell.values, groups.size());
    if (added) groups.push_back(Group{cell.values, 0, 0, 0, {}});
    Group& g = groups[it->second];
    const std::string& s = c.cell_status.at(cell.index);
    (s == "done" ? g.done : s == "failed" ? g.failed : g.missing)++;
  }
  for (const auto& r : c.rows) {
    Group& g = groups[at.at(r.cell->values)];
    for (const auto& [k, v] : r.values)
      if (v && std::isfinite(*v)) g.samples[k].push_back(*v);
  }
  return groups;
}

Stats stats_of(const std::vector<double>& v) {
  Stats s;
  s.n = v.size();
  if (v.empty()) return s;
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(v.size());
  if (v.size() > 1) {
    double ss = 0;
    for (double x : v) ss += (x - s.mean) * (x - s.mean);
    s.std = std::sqrt(ss / static_cast<double>(v.size() - 1));
  }
  return s;
}

std::string group_label(const Collected& c, const Group& g) {
  if (g.values.empty()) return "all";
  std::string s;
  for (std::size_t a = 0; a < g.values.size(); ++a)
    s += (a ? ", " : "") + c.spec.grid.axes[a].key + "=" + g.values[a];
  return s;
}

std::string to_markdown(const Collected& c, const std::vector<std::string>& metrics_in) {
  std::vector<std::string> metrics = metrics_in.empty() ? c.metric_names : metrics_in;
  const bool success = std::find(c.metric_names.begin(), c.metric_names.end(), "success") != c.metric_names.end();
  std::map<std::string, int> n;
  for (const auto& [i, s] : c.cell_status) ++n[s];
  std::ostringstream o;
  o << "# Sweep results\n\n"
    << "Pipeline `" << c.spec.grid.pipeline.string() << "`, " << c.cells.size() << " cells ("
    << c.spec.grid.trials << (c.spec.grid.trials == 1 ? " trial" : " trials") << " per grid point, seeds "
    << c.spec.grid.seed << ".." << c.spec.grid.seed + c.spec.grid.trials - 1 << "): " << n["done"] << " done, "
    << n["failed"] << " failed, " << n["missing"] << " missing.\n\n";
  if (!c.spec.command.empty()) o << "Command: `" << c.spec.command << "`\n\n";
  o << "Each metric: mean ± std (number of records) over the records of the group's cells.\n\n|";
  for (const auto& a : c.spec.grid.axes) o << " " << a.key << " |";
  o << " cells (done/failed/missing) |";
  if (success) o << " success rate |";
  for (const auto& m : metrics) o << " " << m << " |";
  o << "\n|";
  const std::size_t cols = c.spec.grid.axes.size() + 1 + (success ? 1 : 0) + metrics.size();
  for (std::size_t i = 0; i < cols; ++i) o << " --- |";
  o << "\n";
  for (const auto& g : group_rows(c)) {
    o << "|";
    for (const auto& v : g.values) o << " " << v << " |";
    o << " " << g.done << "/" << g.failed << "/" << g.missing << " |";
    if (success) {
      const auto it = g.samples.find("success");
      if (it == g.samples.end() || it->second.empty())
        o << " |";
      else {
        const Stats s = stats_of(it->second);
        o << " " << short_number(100.0 * s.mean) << " % (" << s.n << ") |";
      }
    }
    for (const auto& m : metrics) {
      const auto it = g.samples.find(m);
      if (it == g.samples.end() || it->second.empty()) {
        o << " |";
        continue;
      }
      const Stats s = stats_of(it->second);
      o << " " << short_number(s.mean) << " ± " << short_number(s.std) << " (" << s.n << ") |";
    }
    o << "\n";
  }
  std::vector<int> failed, missing;
  for (const auto& [i, s] : c.cell_status) {
    if (s == "failed") failed.push_back(i);
    if (s == "missing") missing.push_back(i);
  }
  if (!failed.empty()) {
    o << "\n## Failed cells\n\n";
    for (int i : failed) {
      const json rec = cell_record(c.dir, i);
      o << "* cell " << i << ": " << rec.value("reason", std::string("failed"));
      if (rec.contains("error")) o << ": `" << rec["error"].get<std::string>() << "`";
      o << " (" << (cell_dir(c.dir, i) / "log.txt").string() << ")\n";
    }
  }
  if (!missing.empty()) {
    o << "\n## Missing cells (not run yet, running, or interrupted)\n\n";
    for (int i : missing) o << (i == missing.front() ? "" : ", ") << i;
    o << "\n";
  }
  for (const auto& p : c.problems) o << "\n* problem: " << p << "\n";
  return o.str();
}

}  // namespace augplan::sweep
