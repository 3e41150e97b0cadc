#include "sweep_dir.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <limits>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>

#include "augplan/runtime/runner.hpp"

namespace augplan::sweep {
namespace fs = std::filesystem;
using nlohmann::json;

nlohmann::json to_json(const SweepSpec& s) {
  json axes = json::array();
  for (const auto& a : s.grid.axes) axes.push_back({{"key", a.key}, {"values", a.values}});
  json plugin_paths = json::array();
  for (const auto& p : s.run.plugin_paths) plugin_paths.push_back(p.string());
  json run = {{"threads", s.run.threads}, {"timeout_s", s.run.timeout_s}, {"plugin_paths", plugin_paths}};
  run["max_ticks"] = s.run.max_ticks ? json(*s.run.max_ticks) : json(nullptr);
  return {{"format", "augplan-sweep-1"},
          {"pipeline", s.grid.pipeline.string()},
          {"fixed", s.grid.fixed},
          {"axes", axes},
          {"trials", s.grid.trials},
          {"seed", s.grid.seed},
          {"cells", s.cells},
          {"run", run},
          {"command", s.command}};
}

namespace {

// Readers of one field each: a missing field or a wrong type is named ("'run.threads' must be an
// integer from 1 to 256, not a string") instead of the JSON library's "type must be number".
std::string described(const json& v) {
  if (v.is_number() || v.is_null() || v.is_boolean()) return v.dump();
  const std::string t = v.type_name();
  return (t == "array" || t == "object" ? "an " : "a ") + t;
}

const json& field(const json& j, const std::string& key, const std::string& prefix) {
  if (!j.is_object() || !j.contains(key)) throw std::runtime_error("missing '" + prefix + key + "'");
  return j[key];
}

long long integer_field(const json& j, const std::string& key, long long min, long long max,
                        const std::string& prefix = "") {
  const json& v = field(j, key, prefix);
  const std::string range = "an integer from " + std::to_string(min) + " to " + std::to_string(max);
  if (!v.is_number_integer()) throw std::runtime_error("'" + prefix + key + "' must be " + range + ", not " + described(v));
  const bool in_range = v.is_number_unsigned() ? v.get<std::uint64_t>() <= static_cast<std::uint64_t>(max)
                                                 : v.get<long long>() >= min && v.get<long long>() <= max;
  if (!in_range) throw std::runtime_error("'" + prefix + key + "' must be " + range + ", not " + v.dump());
  return v.get<long long>();
}

std::string string_field(const json& j, const std::string& key, const std::string& prefix = "") {
  const json& v = field(j, key, prefix);
  if (!v.is_string()) throw std::runtime_error("'" + prefix + key + "' must be a string, not " + described(v));
  return v.get<std::string>();
}

std::vector<std::string> strings_field(const json& j, const std::string& key, const std::string& prefix = "") {
  const json& v = field(j, key, prefix);
  if (!v.is_array()) throw std::runtime_error("'" + prefix + key + "' must be a list of strings, not " + described(v));
  std::vector<std::string> out;
  for (const auto& e : v) {
    if (!e.is_string())
      throw std::runtime_error("'" + prefix + key + "' must be a list of strings, not hold " + described(e));
    out.push_back(e.get<std::string>());
  }
  return out;
}

}  // namespace

SweepSpec sweep_from_json(const json& j) {
  if (!j.is_object()) throw std::runtime_error("not an augplan sweep (the top level is " + described(j) + ", not an object)");
  if (!j.contains("format") || j["format"] != "augplan-sweep-1") throw std::runtime_error("not an augplan sweep (format)");
  constexpr long long kInt = std::numeric_limits<int>::max();
  constexpr long long kInt64Min = std::numeric_limits<long long>::min(), kInt64Max = std::numeric_limits<long long>::max();
  SweepSpec s;
  s.grid.pipeline = string_field(j, "pipeline");
  s.grid.fixed = strings_field(j, "fixed");
  const json& axes = field(j, "axes", "");
  if (!axes.is_array()) throw std::runtime_error("'axes' must be a list of {key, values}, not " + described(axes));
  for (std::size_t i = 0; i < axes.size(); ++i) {
    const std::string at = "axes[" + std::to_string(i) + "].";
    if (!axes[i].is_object()) throw std::runtime_error("'axes[" + std::to_string(i) + "]' must be {key, values}");
    s.grid.axes.push_back({string_field(axes[i], "key", at), strings_field(axes[i], "values", at), {}});
  }
  s.grid.trials = static_cast<int>(integer_field(j, "trials", 1, kInt));
  s.grid.seed = integer_field(j, "seed", kInt64Min, kInt64Max);
  s.grid.seed_given = true;
  if (s.grid.seed > kInt64Max - (s.grid.trials - 1))
    throw std::runtime_error("'seed' + 'trials' - 1 is past the largest seed " + std::to_string(kInt64Max));
  s.cells = static_cast<int>(integer_field(j, "cells", 1, 10'000'000));
  // The cell count is the grid's: a manifest that disagrees is not one augplan wrote.
  long double product = s.grid.trials;
  for (const auto& a : s.grid.axes) product *= static_cast<long double>(a.values.size());
  if (product != static_cast<long double>(s.cells))
    throw std::runtime_error("'cells' is " + std::to_string(s.cells) + ", but 'trials' times the axes' values give " +
                             std::to_string(static_cast<long long>(std::min(product, 1e18L))));
  const json& r = field(j, "run", "");
  if (!r.is_object()) throw std::runtime_error("'run' must be an object, not " + described(r));
  s.run.threads = static_cast<int>(integer_field(r, "threads", 1, 256, "run."));
  const json& timeout = field(r, "timeout_s", "run.");
  if (!timeout.is_number() || !std::isfinite(timeout.get<double>()) || timeout.get<double>() < 0)
    throw std::runtime_error("'run.timeout_s' must be a number of seconds >= 0, not " + described(timeout));
  s.run.timeout_s = timeout.get<double>();
  if (!field(r, "max_ticks", "run.").is_null()) s.run.max_ticks = integer_field(r, "max_ticks", 1, kInt64Max, "run.");
  for (const auto& p : strings_field(r, "plugin_paths", "run.")) s.run.plugin_paths.emplace_back(p);
  s.command = j.contains("command") ? string_field(j, "command") : "";
  return s;
}

nlohmann::json to_json(const Cell& c, const Grid& g) {
  json values = json::object();
  for (std::size_t a = 0; a < g.axes.size(); ++a) values[g.axes[a].key] = c.values[a];
  return {{"index", c.index}, {"trial", c.trial}, {"seed", c.seed}, {"values", values},
          {"overrides", c.overrides(g)}};
}

bool same_cells(const SweepSpec& a, const SweepSpec& b) {
  json ja = to_json(a), jb = to_json(b);
  for (json* j : {&ja, &jb}) {
    const json ticks = (*j)["run"]["max_ticks"];
    j->erase("run");
    j->erase("command");
    (*j)["max_ticks"] = ticks;
  }
  return ja == jb;
}

fs::path cell_dir(const fs::path& dir, int index) { return dir / std::to_string(index); }

void write_sweep(const fs::path& dir, const SweepSpec& spec, const std::vector<Cell>& cells) {
  // No cell folders: a dry run of a large sweep writes two files (run-cell and the Slurm backend
  // make the folders they need).
  std::string lines;
  for (const auto& c : cells) lines += to_json(c, spec.grid).dump() + "\n";
  write_file_atomically(dir / "cells.jsonl", lines);
  update_sweep_json(dir, to_json(spec));
}

void update_sweep_json(const fs::path& dir, const json& j) {
  json out = j;
  // Keys written by the backends (job ids) survive a rewrite of the grid part.
  if (fs::exists(dir / "sweep.json")) {
    const json old = read_sweep_json(dir);
    if (old.is_object())
      for (const auto& [k, v] : old.items())
        if (!out.contains(k)) out[k] = v;
  }
  write_file_atomically(dir / "sweep.json", out.dump(2) + "\n");
}

std::string read_text(const fs::path& file) {
  std::error_code ec;
  const fs::file_status st = fs::status(file, ec);
  if (!fs::exists(st)) throw std::runtime_error(file.string() + ": not found");
  // An ifstream opens a directory and reads nothing from it.
  if (fs::is_directory(st)) throw std::runtime_error(file.string() + ": is a directory, not a file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw std::runtime_error("cannot read " + file.string());
  return s.str();
}

std::string json_error_text(const std::exception& e) {
  const std::string w = e.what();
  if (w.rfind("[json.exception.", 0) == 0 && w.find("] ") != std::string::npos) return w.substr(w.find("] ") + 2);
  return w;
}

json read_json_file(const fs::path& file) {
  const std::string text = read_text(file);
  try {
    return json::parse(text);
  } catch (const json::exception& e) {
    throw std::runtime_error(file.string() + ": " + json_error_text(e));
  }
}

json read_sweep_json(const fs::path& dir) {
  const fs::path f = dir / "sweep.json";
  if (!fs::exists(f)) throw std::runtime_error(dir.string() + " holds no sweep (no sweep.json)");
  return read_json_file(f);
}

SweepSpec read_sweep(const fs::path& dir) {
  const json j = read_sweep_json(dir);
  try {
    return sweep_from_json(j);
  } catch (const std::exception& e) {
    throw std::runtime_error((dir / "sweep.json").string() + ": " + json_error_text(e));
  }
}

SweepFolder read_sweep_folder(const fs::path& dir) {
  SweepFolder f;
  f.spec = read_sweep(dir);
  f.cells = read_cells(dir, f.spec.grid);
  if (static_cast<int>(f.cells.size()) != f.spec.cells)
    throw std::runtime_error((dir / "cells.jsonl").string() + ": lists " + std::to_string(f.cells.size()) +
                             (f.cells.size() == 1 ? " cell" : " cells") + ", but " + (dir / "sweep.json").string() + " says " + std::to_string(f.spec.cells) +
                             " (cut short?); rerun the sweep's command to rewrite it");
  return f;
}

std::optional<SweepFolder> read_sweep_folder_or_report(const fs::path& dir) {
  try {
    return read_sweep_folder(dir);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return std::nullopt;
  }
}

std::vector<Cell> read_cells(const fs::path& dir, const Grid& grid) {
  const fs::path file = dir / "cells.jsonl";
  std::istringstream in(read_text(file));
  std::vector<Cell> cells;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    try {
      const json j = json::parse(line);
      if (!j.is_object()) throw std::runtime_error("expected a cell {index, trial, seed, values}, not " + described(j));
      Cell c;
      c.index = static_cast<int>(integer_field(j, "index", 0, std::numeric_limits<int>::max()));
      c.trial = static_cast<int>(integer_field(j, "trial", 0, grid.trials - 1));
      c.seed = integer_field(j, "seed", std::numeric_limits<long long>::min(), std::numeric_limits<long long>::max());
      const json& values = field(j, "values", "");
      for (const auto& a : grid.axes) c.values.push_back(string_field(values, a.key, "values."));
      if (c.index != static_cast<int>(cells.size()))
        throw std::runtime_error("cell " + std::to_string(c.index) + " where cell " + std::to_string(cells.size()) +
                                 " was expected (cells out of order)");
      cells.push_back(std::move(c));
    } catch (const std::exception& e) {
      throw std::runtime_error(file.string() + ":" + std::to_string(n) + ": " + json_error_text(e));
    }
  }
  return cells;
}

const char* to_string(CellState s) {
  switch (s) {
    case CellState::Pending: return "pending";
    case CellState::Running: return "running";
    case CellState::Done: return "done";
    case CellState::Failed: return "failed";
  }
  return "?";
}

std::optional<json> done_record(const fs::path& dir, int index) {
  const fs::path f = cell_dir(dir, index) / "DONE";
  std::error_code ec;
  const fs::file_status st = fs::status(f, ec);
  if (!fs::exists(st)) return std::nullopt;
  std::string problem;
  if (fs::is_directory(st)) {
    problem = "is a directory, not a done record";
  } else if (!fs::is_regular_file(st)) {
    problem = "is not a regular file";
  } else {
    try {
      json j = read_json_file(f);
      if (j.is_object() && j.contains("status") && j["status"] == "done") return j;
      problem = "is not a done record ({\"status\": \"done\", ...})";
    } catch (const std::exception& e) {
      std::string why = e.what();
      if (why.rfind(f.string() + ": ", 0) == 0) why.erase(0, f.string().size() + 2);
      problem = "cannot be read (" + why + ")";
    }
  }
  // Once per file: cell_state is asked again and again while a sweep runs.
  static std::mutex mutex;
  static std::set<std::string> warned;
  const std::lock_guard<std::mutex> lock(mutex);
  if (warned.insert(f.string()).second)
    std::cerr << "warning: " << f.string() << " " << problem << "; cell " << index << " counts as not done\n";
  return std::nullopt;
}

CellState cell_state(const fs::path& dir, int index) {
  const fs::path d = cell_dir(dir, index);
  if (done_record(dir, index)) return CellState::Done;
  if (fs::exists(d / "FAILED")) return CellState::Failed;
  if (fs::exists(d / "log.txt.part")) return CellState::Running;
  return CellState::Pending;
}

json cell_record(const fs::path& dir, int index) {
  if (auto done = done_record(dir, index)) return *done;
  const fs::path f = cell_dir(dir, index) / "FAILED";
  if (!fs::exists(f)) return nullptr;
  json rec;
  try {
    rec = read_json_file(f);
  } catch (const std::exception&) {
  }
  if (!rec.is_object()) rec = json{{"status", "failed"}};
  // Callers print these as text.
  for (const char* key : {"reason", "error"})
    if (rec.contains(key) && !rec[key].is_string()) rec[key] = rec[key].dump();
  return rec;
}

void append_event(const fs::path& dir, const std::string& line) {
  const std::string text = line + "\n";
  const int fd = ::open((dir / "events.log").c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) return;  // the event log is a record, not a requirement
  [[maybe_unused]] const ssize_t n = ::write(fd, text.data(), text.size());
  ::close(fd);
}

}  // namespace augplan::sweep
