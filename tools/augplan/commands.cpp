#include "commands.hpp"

#include <spdlog/spdlog.h>

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <iomanip>
#include <iostream>

#include "augplan/runtime/graph.hpp"
#include "augplan/runtime/pipeline_loader.hpp"
#include "augplan/runtime/plugin_registry.hpp"
#include "augplan/runtime/runner.hpp"

namespace augplan::cli {
namespace fs = std::filesystem;

namespace {

bool load_plugins(const CommonOptions& common, PluginRegistry& registry) {
  try {
    registry.load_search_path(PluginRegistry::search_path(common.plugin_paths));
    return true;
  } catch (const PluginError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return false;
  }
}

void print_errors(const ConfigError& e) {
  // The first errors say what is wrong; 100 000 lines of the same mistake do not.
  constexpr std::size_t kMaxPrinted = 20;
  const std::size_t n = e.diagnostics().size();
  for (std::size_t i = 0; i < n && i < kMaxPrinted; ++i) std::cerr << e.diagnostics()[i].str() << "\n";
  if (n > kMaxPrinted) std::cerr << "... and " << n - kMaxPrinted << " more errors\n";
  std::cerr << e.diagnostics().size() << (e.diagnostics().size() == 1 ? " error" : " errors")
            << " in " << (e.diagnostics().empty() ? "" : e.diagnostics().front().where.file) << "\n";
}

// Loads and validates; returns false (after printing why) on failure.
bool load_graph(const CommonOptions& common, const PipelineOptions& pipe, PluginRegistry& registry,
                Graph& graph, int& exit_code) {
  if (!load_plugins(common, registry)) {
    exit_code = kExitPlugin;
    return false;
  }
  try {
    ConfigNode resolved = load_pipeline(pipe.file, pipe.overrides);
    BuildOptions opts;
    opts.output_dir = fs::absolute(pipe.output_dir);
    graph = build_graph(resolved, pipe.file, registry, opts);
    return true;
  } catch (const ConfigError& e) {
    print_errors(e);
    exit_code = kExitInvalid;
    return false;
  } catch (const PluginError& e) {  // a library indexed from its manifest failed to load
    std::cerr << "error: " << e.what() << "\n";
    exit_code = kExitPlugin;
    return false;
  }
}

std::atomic<int> g_interrupt{0};

extern "C" void on_interrupt(int sig) {
  if (g_interrupt.exchange(sig) != 0) ::_exit(128 + sig);  // the second signal: now
}

}  // namespace

const std::atomic<int>& install_interrupt_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_interrupt;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGINT, SIGTERM}) ::sigaction(sig, &sa, nullptr);
  return g_interrupt;
}

int cmd_run(const CommonOptions& common, const PipelineOptions& pipe, const RunCliOptions& opts) {
  PluginRegistry registry;
  Graph graph;
  int code = 0;
  if (!load_graph(common, pipe, registry, graph, code)) return code;
  RunOptions run_opts;
  run_opts.threads = opts.threads;
  if (opts.max_ticks) run_opts.max_ticks = *opts.max_ticks;
  run_opts.interrupt = &install_interrupt_handlers();
  RunResult result;
  try {
    result = run_graph(graph, run_opts);
  } catch (const ConfigError& e) {
    print_errors(e);
    return kExitInvalid;
  }
  const fs::path metrics = opts.metrics_out ? *opts.metrics_out : pipe.output_dir / "metrics.json";
  try {
    write_file_atomically(metrics, metrics_json(graph, result));
    if (opts.timing_out) write_file_atomically(*opts.timing_out, timing_json(result));
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitRunFailed;
  }
  if (!opts.quiet) {
    std::cout << "ran " << result.ticks << " ticks (" << result.sim_time << " s simulated) in "
              << std::fixed << std::setprecision(2) << result.wall_s << " s: "
              << (result.ok ? result.stop_reason : "FAILED") << "\n"
              << format_timing_table(result) << "metrics: " << metrics.string() << "\n";
  }
  if (result.interrupted) {
    std::cerr << "interrupted by signal " << result.interrupted << " after " << result.ticks
              << " ticks; results so far: " << metrics.string() << "\n";
    return 128 + result.interrupted;
  }
  if (!result.ok) {
    std::cerr << "error: " << result.error << "\n";
    return kExitRunFailed;
  }
  return 0;
}

int cmd_validate(const CommonOptions& common, const PipelineOptions& pipe) {
  PluginRegistry registry;
  Graph graph;
  int code = 0;
  if (!load_graph(common, pipe, registry, graph, code)) return code;
  std::cout << pipe.file.string() << ": ok (" << graph.nodes.size() << " stages)\n";
  return 0;
}

int cmd_plugins(const CommonOptions& common) {
  PluginRegistry registry;
  if (!load_plugins(common, registry)) return kExitPlugin;
  std::size_t w = 4;
  for (const auto& t : registry.type_names()) w = std::max(w, t.size());
  std::cout << std::left << std::setw(static_cast<int>(w)) << "type" << "  library\n";
  for (const auto& t : registry.type_names()) {
    const PluginLibrary* lib = registry.library_of(t);
    std::cout << std::left << std::setw(static_cast<int>(w)) << t << "  " << lib->name << " "
              << lib->version << " (" << lib->path.string() << ")\n";  // listed without loading
  }
  return 0;
}

namespace {
std::string constraints(const ParamSpec& p) {
  std::string s;
  if (p.min || p.max)
    s += "range [" + (p.min ? format_param_value(*p.min) : std::string("-inf")) + ", " +
         (p.max ? format_param_value(*p.max) : std::string("inf")) + "]";
  if (!p.choices.empty()) {
    s += s.empty() ? "" : "; ";
    s += "one of:";
    for (const auto& c : p.choices) s += " " + c;
  }
  if (p.length) s += (s.empty() ? "" : "; ") + std::string("length ") + std::to_string(*p.length);
  return s;
}
}  // namespace

int cmd_inspect(const CommonOptions& common, const std::string& type) {
  PluginRegistry registry;
  if (!load_plugins(common, registry)) return kExitPlugin;
  const StageSpec* s = nullptr;
  try {
    s = registry.find(type);
  } catch (const PluginError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitPlugin;
  }
  if (!s) {
    std::cerr << "error: unknown stage type '" << type << "'" << did_you_mean(type, registry.type_names())
              << "; 'augplan plugins' lists the known types\n";
    return kExitUnknownType;
  }
  const PluginLibrary* lib = registry.library_of(type);
  std::cout << s->type << "  (library " << lib->name << " " << lib->version << ")\n  " << s->doc << "\n";
  // The type column fits the longest type: namespaced message names ("example.CircleLap") are long.
  std::size_t type_width = 14;
  for (const auto& i : s->inputs) type_width = std::max(type_width, i.type.size() + 2);
  for (const auto& o : s->outputs) type_width = std::max(type_width, o.type.size() + 2);
  const int tw = static_cast<int>(type_width);
  std::cout << "\ninputs:\n";
  if (s->inputs.empty()) std::cout << "  (none: a source)\n";
  for (const auto& i : s->inputs)
    std::cout << "  " << std::left << std::setw(14) << i.name << std::setw(tw) << i.type
              << (i.required ? "required" : "optional") << (i.latched ? ", latched" : "") << "  "
              << i.doc << "\n";
  std::cout << "\noutputs:\n";
  if (s->outputs.empty()) std::cout << "  (none)\n";
  for (const auto& o : s->outputs)
    std::cout << "  " << std::left << std::setw(14) << o.name << std::setw(tw) << o.type << o.doc << "\n";
  std::cout << "\nparameters:\n";
  if (s->params.empty()) std::cout << "  (none)\n";
  for (const auto& p : s->params) {
    std::cout << "  " << p.name << " (" << to_string(p.type) << (p.unit.empty() ? "" : ", " + p.unit)
              << ")  default: "
              << (p.default_value ? format_param_value(*p.default_value)
                                  : (p.optional ? std::string("(unset)") : std::string("(required)")));
    const std::string c = constraints(p);
    if (!c.empty()) std::cout << "  " << c;
    std::cout << "\n      " << p.doc << "\n";
  }
  return 0;
}

int cmd_graph(const CommonOptions& common, const PipelineOptions& pipe) {
  PluginRegistry registry;
  Graph graph;
  int code = 0;
  if (!load_graph(common, pipe, registry, graph, code)) return code;
  std::cout << to_dot(graph);
  return 0;
}

int cmd_config(const CommonOptions&, const PipelineOptions& pipe) {
  try {
    std::cout << to_yaml(load_pipeline(pipe.file, pipe.overrides));
    return 0;
  } catch (const ConfigError& e) {
    print_errors(e);
    return kExitInvalid;
  }
}

}  // namespace augplan::cli
