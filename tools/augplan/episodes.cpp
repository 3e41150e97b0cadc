// augplan run --episodes N: N trials of one pipeline in one process, seeds base..base+N-1.
//
// Plugins are loaded once; each episode builds its graph afresh (stages are constructed anew, so
// nothing a stage learned in one episode leaks into the next), and the expensive immutable parts
// — worlds, saved maps, network sessions — come from the process's ResourceCache
// (augplan/resource_cache.hpp). Episode k writes <output-dir>/episode_<k>/metrics.json (the
// records of a fresh `augplan run` with ++seed=base+k, plus an "episode" field) and timing.json.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iomanip>
#include <iostream>

#include "augplan/resource_cache.hpp"
#include "augplan/runtime/graph.hpp"
#include "augplan/runtime/pipeline_loader.hpp"
#include "augplan/runtime/plugin_registry.hpp"
#include "augplan/runtime/runner.hpp"
#include "commands.hpp"

namespace augplan::cli {
namespace fs = std::filesystem;

std::string with_episode_field(const std::string& metrics, long long episode) {
  const auto in = nlohmann::ordered_json::parse(metrics);
  nlohmann::ordered_json out;
  for (const auto& [k, v] : in.items()) {
    out[k] = v;
    if (k == "seed") out["episode"] = episode;
  }
  return out.dump(2) + "\n";
}

std::string episode_dir_name(long long k) {
  char name[32];
  std::snprintf(name, sizeof name, "episode_%04lld", k);
  return name;
}

namespace {

void print_config_errors(const ConfigError& e) {
  constexpr std::size_t kMaxPrinted = 20;  // as `augplan validate` prints them
  const std::size_t n = e.diagnostics().size();
  for (std::size_t i = 0; i < n && i < kMaxPrinted; ++i) std::cerr << e.diagnostics()[i].str() << "\n";
  if (n > kMaxPrinted) std::cerr << "... and " << n - kMaxPrinted << " more errors\n";
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int cmd_run_episodes(const CommonOptions& common, const PipelineOptions& pipe, const RunCliOptions& opts) {
  PluginRegistry registry;
  try {
    registry.load_search_path(PluginRegistry::search_path(common.plugin_paths));
  } catch (const PluginError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitPlugin;
  }
  // The base seed: --seed, else the pipeline's own (after the overrides).
  long long base = 0;
  try {
    BuildOptions bo;
    bo.output_dir = fs::absolute(pipe.output_dir);
    const Graph g = build_graph(load_pipeline(pipe.file, pipe.overrides), pipe.file, registry, bo);
    base = opts.seed ? *opts.seed : static_cast<long long>(g.seed);
  } catch (const ConfigError& e) {
    print_config_errors(e);
    return kExitInvalid;
  } catch (const PluginError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitPlugin;
  }
  RunOptions run_opts;
  run_opts.threads = opts.threads;
  if (opts.max_ticks) run_opts.max_ticks = *opts.max_ticks;
  const std::atomic<int>& interrupt = install_interrupt_handlers();
  run_opts.interrupt = &interrupt;

  int failed = 0;
  std::vector<double> overhead_ms;
  const auto all0 = std::chrono::steady_clock::now();
  long long k = 0;
  for (; k < opts.episodes && interrupt.load() == 0; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const long long seed = base + k;
    const fs::path dir = fs::absolute(pipe.output_dir) / episode_dir_name(k);
    std::vector<std::string> overrides = pipe.overrides;
    overrides.push_back("++seed=" + std::to_string(seed));
    std::string status;
    try {
      BuildOptions bo;
      bo.output_dir = dir;
      const Graph graph = build_graph(load_pipeline(pipe.file, overrides), pipe.file, registry, bo);
      RunResult result = run_graph(graph, run_opts);
      write_file_atomically(dir / "metrics.json", with_episode_field(metrics_json(graph, result), k));
      write_file_atomically(dir / "timing.json", timing_json(result));
      double stages_s = 0;
      for (const auto& t : result.timings) stages_s += t.total_s;
      const double wall = seconds_since(t0);
      overhead_ms.push_back(1000.0 * (wall - stages_s));
      status = result.ok ? result.stop_reason : "FAILED: " + result.error;
      if (!result.ok) ++failed;
      if (!opts.quiet)
        std::cout << episode_dir_name(k) << " (seed " << seed << "): " << result.ticks << " ticks, " << std::fixed
                  << std::setprecision(3) << wall << " s wall, " << stages_s << " s in stages: " << status << "\n";
    } catch (const ConfigError& e) {
      // The same pipeline validated above; a seed-dependent construction error ends this
      // episode only, recorded like a failed run.
      ++failed;
      std::string msg;
      for (const auto& d : e.diagnostics()) msg += (msg.empty() ? "" : "; ") + d.str();
      nlohmann::ordered_json j;
      j["pipeline"] = pipe.file.filename().string();
      j["seed"] = seed;
      j["episode"] = k;
      j["status"] = "failed";
      j["error"] = msg;
      j["records"] = nlohmann::ordered_json::array();
      try {
        write_file_atomically(dir / "metrics.json", j.dump(2) + "\n");
      } catch (const std::exception& w) {
        std::cerr << "error: " << w.what() << "\n";
      }
      std::cerr << episode_dir_name(k) << " (seed " << seed << "): FAILED: " << msg << "\n";
    } catch (const std::exception& e) {
      ++failed;
      std::cerr << episode_dir_name(k) << " (seed " << seed << "): FAILED: " << e.what() << "\n";
    }
  }
  const double total = seconds_since(all0);
  if (const int sig = interrupt.load()) {
    std::cerr << "interrupted by signal " << sig << " in " << episode_dir_name(k - 1) << " (its results so far are "
              << "written); episodes " << k << ".." << opts.episodes - 1 << " did not run\n";
    return 128 + sig;
  }
  if (!opts.quiet) {
    std::vector<double> sorted = overhead_ms;
    std::sort(sorted.begin(), sorted.end());
    std::cout << opts.episodes << " episodes (seeds " << base << ".." << base + opts.episodes - 1 << ") in "
              << std::fixed << std::setprecision(2) << total << " s, " << failed << " failed";
    if (!sorted.empty())
      std::cout << "; per-episode overhead beyond the stages (build, construction, files): median " << std::setprecision(1)
                << sorted[sorted.size() / 2] << " ms, first " << overhead_ms.front() << " ms";
    std::cout << "\nshared resources:";
    for (const auto& [kind, c] : ResourceCache::process().all_counts())
      std::cout << " " << kind << " built " << c.builds << ", reused " << c.reuses << ";";
    std::cout << "\nresults: " << (fs::absolute(pipe.output_dir) / "episode_*").string() << "\n";
  }
  return failed ? kExitRunFailed : 0;
}

}  // namespace augplan::cli
