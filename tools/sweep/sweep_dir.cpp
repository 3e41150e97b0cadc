#include <iostream>
#include "sweep_dir.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <fstream>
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

SweepSpec sweep_from_json(const json& j) {
  if (j.value("format", "") != "augplan-sweep-1") throw std::runtime_error("not an augplan sweep (format)");
  SweepSpec s;
  s.grid.pipeline = j.at("pipeline").get<std::string>();
  s.grid.fixed = j.at("fixed").get<std::vector<std::string>>();
  for (const auto& a : j.at("axes")) s.grid.axes.push_back({a.at("key"), a.at("values").get<std::vector<std::string>>()});
  s.grid.trials = j.at("trials");
  s.grid.seed = j.at("seed");
  s.grid.seed_given = true;
  s.cells = j.at("cells");
  const json& r = j.at("run");
  s.run.threads = r.at("threads");
  s.run.timeout_s = r.at("timeout_s");
  if (!r.at("max_ticks").is_null()) s.run.max_ticks = r.at("max_ticks").get<long long>();
  for (const auto& p : r.at("plugin_paths")) s.run.plugin_paths.emplace_back(p.get<std::string>());
  s.command = j.value("command", "");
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
  std::string lines;
  for (const auto& c : cells) {
    lines += to_json(c, spec.grid).dump() + "\n";
    fs::create_directories(cell_dir(dir, c.index));  // Slurm writes slurm.out there and cannot create folders
  }
  write_file_atomically(dir / "cells.jsonl", lines);
  update_sweep_json(dir, to_json(spec));
}

void update_sweep_json(const fs::path& dir, const json& j) {
  json out = j;
  // Keys written by the backends (job ids) survive a rewrite of the grid part.
  if (fs::exists(dir / "sweep.json")) {
    const json old = read_sweep_json(dir);
    for (const auto& [k, v] : old.items())
      if (!out.contains(k)) out[k] = v;
  }
  write_file_atomically(dir / "sweep.json", out.dump(2) + "\n");
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

json read_sweep_json(const fs::path& dir) {
  const fs::path f = dir / "sweep.json";
  if (!fs::exists(f)) throw std::runtime_error(dir.string() + " holds no sweep (no sweep.json)");
  try {
    return json::parse(read_text(f));
  } catch (const json::exception& e) {
    throw std::runtime_error(f.string() + ": " + e.what());
  }
}

SweepSpec read_sweep(const fs::path& dir) {
  try {
    return sweep_from_json(read_sweep_json(dir));
  } catch (const json::exception& e) {
    throw std::runtime_error((dir / "sweep.json").string() + ": " + e.what());
  }
}

SweepFolder read_sweep_folder(const fs::path& dir) {
  SweepFolder f;
  f.spec = read_sweep(dir);
  f.cells = read_cells(dir, f.spec.grid);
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
  std::ifstream in(dir / "cells.jsonl");
  if (!in) throw std::runtime_error("cannot read " + (dir / "cells.jsonl").string());
  std::vector<Cell> cells;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    try {
      const json j = json::parse(line);
      Cell c;
      c.index = j.at("index");
      c.trial = j.at("trial");
      c.seed = j.at("seed");
      for (const auto& a : grid.axes) c.values.push_back(j.at("values").at(a.key));
      if (c.index != static_cast<int>(cells.size())) throw std::runtime_error("cells out of order");
      cells.push_back(std::move(c));
    } catch (const std::exception& e) {
      throw std::runtime_error((dir / "cells.jsonl").string() + ":" + std::to_string(n) + ": " + e.what());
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

CellState cell_state(const fs::path& dir, int index) {
  const fs::path d = cell_dir(dir, index);
  if (fs::exists(d / "DONE")) return CellState::Done;
  if (fs::exists(d / "FAILED")) return CellState::Failed;
  if (fs::exists(d / "log.txt.part")) return CellState::Running;
  return CellState::Pending;
}

json cell_record(const fs::path& dir, int index) {
  const fs::path d = cell_dir(dir, index);
  for (const char* name : {"DONE", "FAILED"}) {
    if (!fs::exists(d / name)) continue;
    try {
      return json::parse(read_text(d / name));
    } catch (const std::exception&) {
      return json{{"status", std::string(name) == "DONE" ? "done" : "failed"}};
    }
  }
  return nullptr;
}

void append_event(const fs::path& dir, const std::string& line) {
  const std::string text = line + "\n";
  const int fd = ::open((dir / "events.log").c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) return;  // the event log is a record, not a requirement
  [[maybe_unused]] const ssize_t n = ::write(fd, text.data(), text.size());
  ::close(fd);
}

}  // namespace augplan::sweep
