// The augplan CLI subcommands. Exit codes: 0 ok, 1 run failed, 2 invalid pipeline,
// 3 plugin could not be loaded, 4 unknown stage type.
#pragma once

#include <atomic>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "augplan/version.hpp"

namespace augplan::cli {

inline constexpr int kExitRunFailed = 1;
inline constexpr int kExitInvalid = 2;
inline constexpr int kExitPlugin = 3;
inline constexpr int kExitUnknownType = 4;

struct CommonOptions {
  std::vector<std::filesystem::path> plugin_paths;
  std::string log_level = "info";
};

struct PipelineOptions {
  std::filesystem::path file;
  std::vector<std::string> overrides;
  std::filesystem::path output_dir = "augplan_out";
};

struct RunCliOptions {
  std::optional<std::filesystem::path> metrics_out;
  std::optional<std::filesystem::path> timing_out;
  int threads = 1;
  std::optional<long long> max_ticks;
  bool quiet = false;
  long long episodes = 0;              // > 0: run that many episodes (seeds base..base+N-1)
  std::optional<long long> seed;       // base seed (default: the pipeline's)
};

int cmd_run(const CommonOptions&, const PipelineOptions&, const RunCliOptions&);
/// SIGINT/SIGTERM handlers for runs: the first signal is stored (the run ends after its current
/// tick and writes its results), a second one exits at once with 128 + signal.
const std::atomic<int>& install_interrupt_handlers();

/// `run --episodes N`: N trials in this process (tools/augplan/episodes.cpp).
int cmd_run_episodes(const CommonOptions&, const PipelineOptions&, const RunCliOptions&);
/// `metrics` (metrics_json) with "episode": k after "seed".
std::string with_episode_field(const std::string& metrics, long long episode);
/// "episode_0007".
std::string episode_dir_name(long long k);
int cmd_validate(const CommonOptions&, const PipelineOptions&);
int cmd_plugins(const CommonOptions&);
int cmd_inspect(const CommonOptions&, const std::string& type);
int cmd_graph(const CommonOptions&, const PipelineOptions&);
int cmd_config(const CommonOptions&, const PipelineOptions&);

}  // namespace augplan::cli
