// augplan — command-line front end: run, validate, plugins, inspect, graph, config, and the
// sweep tools (sweep, run-cell, collect; tools/sweep).
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <charconv>
#include <climits>
#include <filesystem>
#include <iostream>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "commands.hpp"
#include "sweep_cli.hpp"

namespace {

// CLI11's own NonNegativeNumber prints its bound as a 300-digit double, and a value past the
// range of long long is clamped without a word: integers are checked here, with short messages.
CLI::Validator integer_at_least(long long min, const std::string& expected, const std::string& desc) {
  return CLI::Validator(
      [min, expected](std::string& s) -> std::string {
        long long v = 0;
        const char* end = s.data() + s.size();
        const auto [p, ec] = std::from_chars(s.data(), end, v);
        if (ec == std::errc::result_out_of_range && s.rfind('-', 0) != 0)
          return s + " is too large (at most " + std::to_string(LLONG_MAX) + ")";
        if (ec != std::errc() || p != end || v < min) return "expected " + expected + ", got '" + s + "'";
        return "";
      },
      desc);
}

// A closed loop allocates and frees the same frame-sized buffers every tick. glibc serves blocks
// over its (adaptive) mmap threshold with fresh mappings and hands freed heap tops back to the
// kernel, so each tick paid page faults to zero that memory again (measured on the main job:
// about 0.35 ms of a 21 ms tick). Heap blocks up to 32 MiB (glibc's largest threshold) and up to
// 512 MiB of free heap are kept instead; what is computed does not change.
void keep_freed_memory() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 512 * 1024 * 1024);
#endif
}

}  // namespace

int main(int argc, char** argv) {
  using namespace augplan::cli;
  keep_freed_memory();
  // CLI11 takes a lone "++" for the end of a subcommand's arguments and drops it, so the command
  // ran as if it were not there; "+" and "~" alone are no overrides either.
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "++" || a == "+" || a == "~") {
      std::cerr << "error: '" << a << "' on the command line is an override prefix without a key; "
                << "expected key=value, +key=value, ++key=value or ~key\n";
      return kExitInvalid;
    }
  }
  CLI::App app{"augplan — augmented-perception planning pipelines"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("augplan ") + augplan::kFrameworkVersion);
  CommonOptions common;
  auto add_common = [&](CLI::App* sub) {
    // One path per flag: a word after it is an override again (it used to be taken as a path).
    sub->add_option("--plugin-path", common.plugin_paths,
                    "folder or .so to search for plugins first (one per flag, repeatable); then "
                    "$AUGPLAN_PLUGIN_PATH, then this installation's plugins")
        ->allow_extra_args(false);
    sub->add_option("--log-level", common.log_level, "trace, debug, info, warn, error, off")
        ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}));
  };
  PipelineOptions pipe;
  auto add_pipeline = [&](CLI::App* sub) {
    sub->add_option("pipeline", pipe.file, "pipeline YAML file")->required();
    sub->add_option("overrides", pipe.overrides,
                    "overrides in Hydra's grammar: key=value, +key=value, ++key=value, ~key "
                    "(e.g. map.params.voxel_size=0.05)");
    sub->add_option("--output-dir", pipe.output_dir,
                    "folder for files the stages write (relative output paths)");
  };

  auto* run = app.add_subcommand("run", "validate and run a pipeline");
  add_common(run);
  add_pipeline(run);
  RunCliOptions run_opts;
  run->add_option("--out", run_opts.metrics_out,
                  "metrics JSON file (default: <output-dir>/metrics.json)");
  run->add_option("--timing", run_opts.timing_out, "also write the per-stage timing as JSON");
  run->add_option("--threads", run_opts.threads,
                  "worker threads for independent stages (results are identical for any value)")
      ->check(CLI::Range(1, 256));
  run->add_option("--ticks", run_opts.max_ticks, "stop after this many ticks")
      ->check(integer_at_least(1, "a positive integer", "POSITIVE"));
  run->add_flag("--quiet", run_opts.quiet, "do not print the timing table");
  run->add_option("--episodes", run_opts.episodes,
                  "run N episodes in this process, seeds base..base+N-1, each into <output-dir>/episode_<k>/; "
                  "worlds, saved maps and network sessions are built once")
      ->check(CLI::Range(1LL, 100000000LL));
  run->add_option("--seed", run_opts.seed, "the run's seed (with --episodes: the first episode's); default: the pipeline's")
      ->check(integer_at_least(0, "a non-negative integer", "NONNEGATIVE"));

  auto* validate = app.add_subcommand("validate", "check a pipeline without running it");
  add_common(validate);
  add_pipeline(validate);

  auto* plugins = app.add_subcommand("plugins", "list stage types and their libraries");
  add_common(plugins);

  auto* inspect = app.add_subcommand("inspect", "show a stage type's ports and parameters");
  add_common(inspect);
  std::string type;
  inspect->add_option("type", type, "stage type, e.g. map.tsdf")->required();

  auto* graph = app.add_subcommand("graph", "print the pipeline graph");
  add_common(graph);
  add_pipeline(graph);
  bool dot = false;
  graph->add_flag("--dot", dot, "Graphviz format (the default and only format)");

  auto* config = app.add_subcommand("config", "print the resolved YAML (includes, variables, overrides applied)");
  add_common(config);
  add_pipeline(config);

  auto sweeps = augplan::sweep::add_sweep_commands(app, common.plugin_paths, common.log_level);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  spdlog::set_level(spdlog::level::from_str(common.log_level));
  // A path given on the command line is meant to be there (a missing $AUGPLAN_PLUGIN_PATH entry
  // is skipped, as PATH's are).
  for (const std::filesystem::path& p : common.plugin_paths) {
    std::error_code ec;
    if (!std::filesystem::exists(p, ec)) {
      std::cerr << "error: --plugin-path " << p.string() << ": no such file or folder\n";
      return 2;
    }
  }

  if (run->parsed()) {
    if (run_opts.episodes > 0) return cmd_run_episodes(common, pipe, run_opts);
    if (run_opts.seed) pipe.overrides.push_back("++seed=" + std::to_string(*run_opts.seed));
    return cmd_run(common, pipe, run_opts);
  }
  if (validate->parsed()) return cmd_validate(common, pipe);
  if (plugins->parsed()) return cmd_plugins(common);
  if (inspect->parsed()) return cmd_inspect(common, type);
  if (graph->parsed()) return cmd_graph(common, pipe);
  if (config->parsed()) return cmd_config(common, pipe);
  bool handled = false;
  const int code = augplan::sweep::run_sweep_commands(*sweeps, argc, argv, handled);
  if (handled) return code;
  return 1;
}
