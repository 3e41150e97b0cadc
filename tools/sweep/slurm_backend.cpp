#include "slurm_backend.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "augplan/runtime/runner.hpp"
#include "local_backend.hpp"

namespace augplan::sweep {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

bool have_program(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream ss(path ? path : "");
  std::string d;
  while (std::getline(ss, d, ':'))
    if (!d.empty() && ::access((fs::path(d) / name).c_str(), X_OK) == 0) return true;
  return false;
}

// Runs a command, returns (exit status, stdout).
std::pair<int, std::string> capture(const std::string& cmd) {
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return {-1, ""};
  std::string out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int st = ::pclose(p);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, out};
}

// The job ids recorded in sweep.json. They are passed to squeue through a shell, so only what
// Slurm writes (digits, '_' for array tasks) is accepted; anything else is an error naming the file.
std::vector<std::string> recorded_jobs(const fs::path& dir) {
  std::vector<std::string> ids;
  if (!fs::exists(dir / "sweep.json")) return ids;  // a new sweep folder
  const json j = read_sweep_json(dir);
  if (!j.is_object() || !j.contains("slurm_jobs")) return ids;
  const std::string file = (dir / "sweep.json").string();
  const json& jobs = j["slurm_jobs"];
  if (!jobs.is_array()) throw std::runtime_error(file + ": 'slurm_jobs' must be a list of {job_id, ...}");
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const json& job = jobs[i];
    const std::string at = file + ": slurm_jobs[" + std::to_string(i) + "]";
    if (!job.is_object() || !job.contains("job_id") || !job["job_id"].is_string())
      throw std::runtime_error(at + ": expected {\"job_id\": \"<digits>\", ...}");
    const std::string id = job["job_id"].get<std::string>();
    if (id.empty() || id.size() > 64 || id.find_first_not_of("0123456789_") != std::string::npos)
      throw std::runtime_error(at + ": job_id " + json(id).dump() +
                               " is not a Slurm job id (digits and '_' only); remove it from the file");
    ids.push_back(id);
  }
  return ids;
}

}  // namespace

std::string sbatch_arg_problem(const std::string& arg) {
  // Quoted, with control characters visible (a newline shows as \n).
  std::string shown = "'";
  for (const char c : arg) {
    if (c == '\n') shown += "\\n";
    else if (c == '\r') shown += "\\r";
    else if (static_cast<unsigned char>(c) < 0x20) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", static_cast<unsigned>(c));
      shown += hex;
    } else {
      shown += c;
    }
  }
  shown += "'";
  if (arg.find_first_of(std::string("\n\r\0", 3)) != std::string::npos)
    return "--slurm-arg " + shown + " contains a newline, carriage return or NUL: give one sbatch option per --slurm-arg";
  if (arg.empty() || arg[0] != '-')
    return "--slurm-arg " + shown + " is not an sbatch option: write it as --name=value (e.g. --partition=gpu)";
  // sbatch reads several options from one #SBATCH line, takes unique prefixes of long options
  // (--arr) and -a for --array.
  std::istringstream words(arg);
  for (std::string w; words >> w;) {
    const std::string name = w.substr(0, w.find('='));
    if ((name.size() >= 4 && std::string("--array").rfind(name, 0) == 0) || (w.size() >= 2 && w[0] == '-' && w[1] == 'a'))
      return "--slurm-arg " + shown + ": the sweep writes its own --array (--jobs K sets its %K limit)";
  }
  return "";
}

std::string array_ranges(const std::vector<int>& ids_in) {
  std::vector<int> ids = ids_in;
  std::sort(ids.begin(), ids.end());
  std::string s;
  for (std::size_t i = 0; i < ids.size();) {
    std::size_t j = i;
    while (j + 1 < ids.size() && ids[j + 1] == ids[j] + 1) ++j;
    s += (s.empty() ? "" : ",") + std::to_string(ids[i]) + (j > i ? "-" + std::to_string(ids[j]) : "");
    i = j + 1;
  }
  return s;
}

int submit_slurm(const fs::path& dir, const SweepSpec& spec, const std::vector<Cell>& cells, const SlurmOptions& opt) {
  for (const auto& a : opt.sbatch_args)
    if (const std::string problem = sbatch_arg_problem(a); !problem.empty()) {
      std::cerr << "error: " << problem << "\n";
      return 2;
    }
  const int cpt = std::max(1, opt.cells_per_task);
  std::set<int> tasks;
  for (const auto& c : cells) {
    const CellState s = cell_state(dir, c.index);
    if (s == CellState::Done || (s == CellState::Failed && !opt.retry_failed)) continue;
    tasks.insert(c.index / cpt);
  }
  if (tasks.empty()) {
    std::cerr << "sweep " << dir.string() << ": nothing to submit, " << failure_summary(dir, cells);
    return 0;
  }
  const std::vector<int> ids(tasks.begin(), tasks.end());
  if (ids.back() >= 1001)
    std::cerr << "note: task ids go up to " << ids.back()
              << "; Slurm's default MaxArraySize (1001) rejects ids above 1000: use --cells-per-task\n";
  std::string array = array_ranges(ids);
  if (opt.array_limit > 0) array += "%" + std::to_string(opt.array_limit);

  const fs::path sdir = dir / "slurm";
  fs::create_directories(sdir);
  // One task per cell writes DIR/<cell>/slurm.out, and Slurm does not create folders.
  if (cpt == 1)
    for (const int id : ids) fs::create_directories(cell_dir(dir, id));
  const std::string exe = shell_quote(opt.self_exe.string()), d = shell_quote(dir.string());
  const std::string flags = opt.retry_failed ? "" : " --skip-failed";
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# Written by augplan sweep: one array task per " << (cpt == 1 ? "cell" : std::to_string(cpt) + " cells")
    << ". Resubmit with the same `augplan sweep ... --backend slurm` command: DONE cells are skipped.\n"
    << "#SBATCH --job-name=augplan-sweep\n"
    << "#SBATCH --array=" << array << "\n"
    << "#SBATCH --output=" << (cpt == 1 ? (dir / "%a" / "slurm.out").string() : (sdir / "task_%a.out").string())
    << "\n"
    << "#SBATCH --open-mode=append\n"
    << "#SBATCH --cpus-per-task=" << spec.run.threads << "\n";
  for (const auto& a : opt.sbatch_args) s << "#SBATCH " << a << "\n";
  s << "set -u\n";
  if (cpt == 1) {
    s << "exec " << exe << " run-cell " << d << " --cell \"$SLURM_ARRAY_TASK_ID\"" << flags << "\n";
  } else {
    // The task's cells run in one worker process (plugins, worlds, maps loaded once).
    s << "first=$((SLURM_ARRAY_TASK_ID * " << cpt << "))\n"
      << "last=$((first + " << cpt - 1 << "))\n"
      << "(( last > " << cells.size() - 1 << " )) && last=" << cells.size() - 1 << "\n"
      << "exec " << exe << " run-cell " << d << " --cells \"$first-$last\"" << flags << "\n";
  }
  const fs::path script = sdir / "sweep.sbatch";
  write_file_atomically(script, s.str());
  fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec, fs::perm_options::add);

  if (opt.dry_run) {
    std::cout << "wrote " << script.string() << " (" << ids.size() << " tasks, --array=" << array
              << "); submit with: sbatch " << script.string() << "\n";
    return 0;
  }
  if (!have_program("sbatch")) {
    std::cerr << "error: sbatch not found in PATH; " << script.string() << " is written (--dry-run only writes it)\n";
    return 1;
  }
  const auto [code, out] = capture("sbatch --parsable " + shell_quote(script.string()) + " 2>&1");
  std::string job = out.substr(0, out.find_first_of(";\n"));
  if (code != 0 || job.empty() || job.find_first_not_of("0123456789") != std::string::npos) {
    std::cerr << "error: sbatch failed (exit " << code << "): " << out;
    return 1;
  }
  try {
    json j = read_sweep_json(dir);
    if (!j.contains("slurm_jobs")) j["slurm_jobs"] = json::array();
    j["slurm_jobs"].push_back({{"job_id", job}, {"array", array}, {"tasks", ids.size()},
                               {"cells_per_task", cpt}, {"submitted", std::time(nullptr)}});
    update_sweep_json(dir, j);
    std::string all;
    for (const auto& id : recorded_jobs(dir)) all += id + "\n";
    write_file_atomically(sdir / "job_ids", all);
  } catch (const std::exception& e) {
    std::cerr << "error: Slurm job " << job << " was submitted, but recording it failed: " << e.what() << "\n";
    return 1;
  }
  std::cout << "submitted Slurm job " << job << ": " << ids.size() << " tasks (--array=" << array
            << "); progress: augplan sweep --status " << dir.string() << "\n";
  return 0;
}

std::string active_slurm_jobs(const fs::path& dir) {
  const std::vector<std::string> jobs = recorded_jobs(dir);
  if (jobs.empty() || !have_program("squeue")) return "";
  std::string out;
  for (const auto& j : jobs) {
    const auto [code, text] = capture("squeue -h -r -j " + shell_quote(j) + " -o %T 2>/dev/null");
    if (code != 0) continue;
    std::map<std::string, int> states;
    std::stringstream ss(text);
    for (std::string st; ss >> st;) ++states[st];
    if (states.empty()) continue;
    std::string s;
    for (const auto& [st, k] : states) s += (s.empty() ? "" : ", ") + std::to_string(k) + " " + st;
    out += (out.empty() ? "" : "; ") + j + " (" + s + ")";
  }
  return out;
}

int sweep_status(const fs::path& dir_in, double wait_s) {
  const fs::path dir = fs::absolute(dir_in);
  const auto folder = read_sweep_folder_or_report(dir);
  if (!folder) return 2;
  const std::vector<Cell>& cells = folder->cells;
  std::vector<std::string> jobs;
  try {
    jobs = recorded_jobs(dir);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  const bool squeue = !jobs.empty() && have_program("squeue");
  const auto t0 = std::chrono::steady_clock::now();
  for (;;) {
    std::map<CellState, int> n;
    for (const auto& c : cells) ++n[cell_state(dir, c.index)];
    std::map<std::string, int> queued;
    if (squeue) {
      std::string ids;
      for (const auto& j : jobs) ids += (ids.empty() ? "" : ",") + j;
      const auto [code, out] = capture("squeue -h -r -j " + shell_quote(ids) + " -o %T 2>/dev/null");
      std::stringstream ss(out);
      std::string state;
      while (code == 0 && ss >> state) ++queued[state];
    }
    const int open = n[CellState::Pending] + n[CellState::Running];
    const bool gone = squeue && queued.empty();
    const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (open == 0 || wait_s <= 0 || waited >= wait_s || gone) {
      std::cout << dir.string() << ": " << failure_summary(dir, cells, 20);
      if (squeue) {
        std::cout << "slurm job" << (jobs.size() > 1 ? "s " : " ");
        for (std::size_t i = 0; i < jobs.size(); ++i) std::cout << (i ? "," : "") << jobs[i];
        if (queued.empty()) std::cout << ": no tasks queued or running";
        else {
          std::cout << ":";
          for (const auto& [state, k] : queued) std::cout << " " << k << " " << state;
        }
        std::cout << "\n";
      }
      if (open == 0) return n[CellState::Failed] ? 1 : 0;
      return 3;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
}

}  // namespace augplan::sweep
