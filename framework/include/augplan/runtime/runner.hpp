// augplan runtime — runs a validated graph on the simulated clock.
//
// Scheduling rules (deterministic):
//  * Tick k has simulated time t = k * clock.dt. Stages run in topological order; stages on the
//    same level (no forward path between them) may run in parallel with identical results.
//  * A stage is scheduled on tick k when its `rate` allows it (default: every tick).
//  * A stage with non-latched forward inputs runs when at least one of them got a packet in this
//    tick and every required input has a value. A stage without such inputs (a source) runs on
//    every scheduled tick until it calls end_of_stream().
//  * Latched inputs hold the newest packet from this or any earlier tick. Back-edge inputs hold
//    the newest packet produced before this tick.
//  * The run ends at clock.duration / clock.max_ticks, on request_stop(), or after the tick in
//    which every input-less stage has ended its stream (stages fed only by latched or back-edge
//    inputs run every tick but do not keep the run alive).
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "augplan/atomic_file.hpp"  // write_file_atomically, for the tools writing results
#include "augplan/messages.hpp"
#include "augplan/runtime/graph.hpp"

namespace augplan {

struct RunOptions {
  int threads = 1;                      // >1: run independent stages of a level in parallel
  std::optional<std::int64_t> max_ticks;  // overrides clock.max_ticks when smaller
  /// When set and non-zero (e.g. by a SIGINT/SIGTERM handler storing the signal number), the run
  /// ends after the current tick: finish() runs for every stage and the result is `interrupted`.
  const std::atomic<int>* interrupt = nullptr;
};

struct StageTiming {
  std::string name;
  std::string type;
  std::int64_t calls = 0;
  double total_s = 0, mean_s = 0, std_s = 0, min_s = 0, max_s = 0;
};

struct MetricsRecord {
  std::string stage;
  std::int64_t tick = 0;
  double time = 0.0;
  bool summary = false;  // reported from finish()
  std::shared_ptr<const Metrics> metrics;
};

struct RunResult {
  bool ok = true;
  int interrupted = 0;  // the signal (RunOptions::interrupt) that ended the run early; 0 = none
  std::string error;  // set when !ok: which stage failed, at which tick, and why
  std::int64_t ticks = 0;
  double sim_time = 0.0;
  std::string stop_reason;
  double wall_s = 0.0;
  std::vector<StageTiming> timings;  // graph order
  /// Per tick run, the process() times of its stages summed (s): one core's cost of the tick.
  std::vector<double> tick_stage_s;
  std::vector<MetricsRecord> records;  // (tick, graph order, emission order); summaries last
};

/// Creates every stage and runs the graph. Stage construction errors are thrown as ConfigError
/// (ParamError located at its parameter); errors while running end the run with ok = false and
/// keep every record produced so far.
RunResult run_graph(const Graph& graph, const RunOptions& options = {});

/// RunResult::tick_stage_s summarised (p90: the smallest value >= 90 % of the ticks).
struct TickTiming {
  std::int64_t ticks = 0;
  double mean_s = 0, median_s = 0, p90_s = 0, max_s = 0;
};
TickTiming tick_timing(const RunResult& result);

/// The per-stage timing table, aligned columns, times in milliseconds, then the per-tick line.
std::string format_timing_table(const RunResult& result);

/// Metrics file content (JSON). Contains no wall-clock figures, so that the same config and
/// seed give byte-identical files.
std::string metrics_json(const Graph& graph, const RunResult& result);
/// Timing as JSON (wall-clock; differs between runs).
std::string timing_json(const RunResult& result);

}  // namespace augplan
