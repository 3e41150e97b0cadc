// augplan sweep — the `sweep`, `run-cell` and `collect` subcommands of the augplan CLI.
// `collect` runs the separate augplan-collect program next to this binary (git style), so that
// the main binary does not link OpenCV.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace augplan::sweep {

struct SweepCommands;

/// Registers the subcommands; `plugin_paths` and `log_level` are the CLI's common options.
std::shared_ptr<SweepCommands> add_sweep_commands(CLI::App& app, std::vector<std::filesystem::path>& plugin_paths,
                                                  std::string& log_level);

/// Runs the parsed subcommand; returns false in `handled` when none of these was parsed.
int run_sweep_commands(const SweepCommands& cmds, int argc, char** argv, bool& handled);

}  // namespace augplan::sweep
