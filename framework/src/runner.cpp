#include "augplan/runtime/runner.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <utility>

#include "augplan/version.hpp"
#include "thread_pool.hpp"

namespace augplan {
namespace {

using Clock = std::chrono::steady_clock;

std::shared_ptr<spdlog::sinks::sink> shared_sink() {
  static auto sink = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  return sink;
}

struct OutputSlot {
  std::shared_ptr<const Message> last;
  std::int64_t last_tick = -1;
};

struct Welford {
  std::int64_t n = 0;
  double mean = 0, m2 = 0, total = 0, min = 0, max = 0;
  void add(double x) {
    ++n;
    total += x;
    const double d = x - mean;
    mean += d / static_cast<double>(n);
    m2 += d * (x - mean);
    min = n == 1 ? x : std::min(min, x);
    max = n == 1 ? x : std::max(max, x);
  }
};

class Context final : public StageContext {
 public:
  Context(const GraphNode& node, double dt)
      : node_(node), rng_(node.seed), dt_(dt),
        logger_(std::make_shared<spdlog::logger>(node.name, shared_sink())) {
    logger_->set_level(spdlog::get_level());
  }
  const std::string& name() const override { return node_.name; }
  const std::string& type() const override { return node_.spec->type; }
  const Params& params() const override { return node_.params; }
  Rng& rng() override { return rng_; }
  std::uint64_t seed() const override { return node_.seed; }
  spdlog::logger& log() const override { return *logger_; }
  double dt() const override { return dt_; }
  const PortTypes& port_types() const override { return node_.types; }
  void report(const Metrics& record) override {
    auto m = std::make_shared<Metrics>(record);
    std::lock_guard<std::mutex> lock(mutex_);
    summaries.push_back(std::move(m));
  }
  std::vector<std::shared_ptr<const Metrics>> summaries;

 private:
  const GraphNode& node_;
  Rng rng_;
  double dt_;
  std::shared_ptr<spdlog::logger> logger_;
  std::mutex mutex_;
};

struct NodeState {
  std::unique_ptr<Context> ctx;
  std::unique_ptr<Stage> stage;
  std::vector<OutputSlot> outputs;
  std::vector<std::shared_ptr<const Message>> back_values;  // per input, snapshot at tick start
  bool is_source = true;     // no non-latched forward inputs: runs every scheduled tick
  bool drives_run = false;   // input-less (or StageSpec::drives_run): decides when the run ends
  bool has_inputs = false;   // any input connected
  bool ended = false;
  std::string stop_reason;
  std::string error;
  Welford timing;
  double tick_s = 0.0;  // process() time in the current tick
  std::vector<MetricsRecord> records;
};

class NodeIo final : public Io {
 public:
  NodeIo(const GraphNode& node, NodeState& state, std::int64_t tick, double time)
      : node_(node), state_(state), tick_(tick), time_(time) {}
  std::int64_t tick() const override { return tick_; }
  double time() const override { return time_; }
  bool fresh(std::string_view port) const override { return fresh_[index_of(port)]; }
  void end_of_stream() override { state_.ended = true; }
  void request_stop(std::string_view reason) override {
    if (state_.stop_reason.empty()) state_.stop_reason = std::string(reason);
  }

  std::vector<std::shared_ptr<const Message>> values_;
  std::vector<bool> fresh_;

 protected:
  std::shared_ptr<const Message> input_message(std::string_view port) const override {
    return values_[index_of(port)];
  }
  void emit_message(std::string_view port, std::shared_ptr<const Message> msg) override {
    const auto& outs = node_.spec->outputs;
    std::size_t i = 0;
    while (i < outs.size() && outs[i].name != port) ++i;
    if (i == outs.size())
      throw std::logic_error("emit on undeclared output '" + std::string(port) + "'");
    if (!msg) throw std::logic_error("emit of a null message on '" + std::string(port) + "'");
    const std::string& declared = node_.types.outputs.at(outs[i].name);
    if (declared != kAnyType && msg->type_name() != declared)
      throw std::logic_error("output '" + std::string(port) + "' is declared " + declared +
                             " but a " + std::string(msg->type_name()) + " was emitted");
    OutputSlot& slot = state_.outputs[i];
    if (slot.last_tick == tick_)
      throw std::logic_error("output '" + std::string(port) + "' emitted twice in one tick");
    slot.last = msg;
    slot.last_tick = tick_;
    if (auto m = message_cast<Metrics>(msg))
      state_.records.push_back({node_.name, tick_, time_, false, m});
  }

 private:
  std::size_t index_of(std::string_view port) const {
    const auto& ins = node_.spec->inputs;
    for (std::size_t i = 0; i < ins.size(); ++i)
      if (ins[i].name == port) return i;
    throw std::logic_error("stage '" + node_.name + "' read undeclared input '" + std::string(port) + "'");
  }
  const GraphNode& node_;
  NodeState& state_;
  std::int64_t tick_;
  double time_;
};

bool scheduled(const GraphNode& node, std::int64_t tick, double dt) {
  if (!node.rate_hz || tick == 0) return true;
  // Run when the rate's period count changes between the previous tick and this one.
  const double eps = 1e-9;
  const auto count = [&](std::int64_t k) {
    return std::floor(static_cast<double>(k) * dt * *node.rate_hz + eps);
  };
  return count(tick) != count(tick - 1);
}

}  // namespace

RunResult run_graph(const Graph& graph, const RunOptions& options) {
  RunResult result;
  const auto wall_start = Clock::now();
  const std::size_t n = graph.nodes.size();
  std::vector<NodeState> states(n);

  // Create stages in order; failures here are configuration errors.
  for (std::size_t i = 0; i < n; ++i) {
    const GraphNode& node = graph.nodes[i];
    NodeState& st = states[i];
    st.ctx = std::make_unique<Context>(node, graph.clock.dt);
    st.outputs.resize(node.spec->outputs.size());
    st.back_values.resize(node.inputs.size());
    for (const auto& b : node.inputs) {
      if (b.connected && !b.back_edge && !b.spec->latched) st.is_source = false;
      if (b.connected) st.has_inputs = true;
    }
    st.drives_run = !st.has_inputs || node.spec->drives_run;
    try {
      st.stage = node.spec->create(*st.ctx);
      if (!st.stage) throw std::runtime_error("create() returned no stage");
    } catch (const ParamError& e) {
      const ConfigNode* params = graph.resolved.find("stages")->find(node.name)->find("params");
      const ConfigNode* v = params && params->is_map() ? params->find(e.key()) : nullptr;
      throw ConfigError(Diagnostic{v ? v->location() : node.where, node.name, "params." + e.key(), e.what()});
    } catch (const std::exception& e) {
      throw ConfigError(Diagnostic{node.where, node.name, "",
                                   "stage " + node.spec->type + " failed to start: " + e.what()});
    }
  }

  // Levels: stages with equal level have no forward path between them.
  int max_level = 0;
  for (const auto& node : graph.nodes) max_level = std::max(max_level, node.level);
  std::vector<std::vector<std::size_t>> levels(max_level + 1);
  for (std::size_t i = 0; i < n; ++i) levels[graph.nodes[i].level].push_back(i);

  std::int64_t limit = graph.clock.max_ticks;
  if (options.max_ticks) limit = std::min(limit, *options.max_ticks);
  if (graph.clock.duration) {
    // Validation bounds duration / dt, but a double that is NaN, infinite or past int64 must
    // never be cast (undefined; it came out as 0 ticks): such a count leaves the limit alone.
    const double ticks = std::ceil(*graph.clock.duration / graph.clock.dt - 1e-9);
    if (ticks < static_cast<double>(limit)) limit = ticks > 0 ? static_cast<std::int64_t>(ticks) : 0;
  }

  const int threads = std::max(1, options.threads);
  std::unique_ptr<ThreadPool> pool;
  if (threads > 1) pool = std::make_unique<ThreadPool>(threads);

  auto run_node = [&](std::size_t i, std::int64_t tick, double time) {
    const GraphNode& node = graph.nodes[i];
    NodeState& st = states[i];
    if (st.ended || !scheduled(node, tick, graph.clock.dt)) return;
    NodeIo io(node, st, tick, time);
    io.values_.resize(node.inputs.size());
    io.fresh_.assign(node.inputs.size(), false);
    bool triggered = st.is_source;
    for (std::size_t k = 0; k < node.inputs.size(); ++k) {
      const InputBinding& b = node.inputs[k];
      if (!b.connected) continue;
      if (b.back_edge) {
        io.values_[k] = st.back_values[k];
        io.fresh_[k] = io.values_[k] && states[b.source_node].outputs[b.source_output].last_tick == tick - 1;
      } else {
        const OutputSlot& slot = states[b.source_node].outputs[b.source_output];
        const bool is_fresh = slot.last_tick == tick;
        io.fresh_[k] = is_fresh;
        if (b.spec->latched) {
          io.values_[k] = slot.last;
        } else {
          io.values_[k] = is_fresh ? slot.last : nullptr;
          triggered = triggered || is_fresh;
        }
      }
    }
    if (!triggered) return;
    for (std::size_t k = 0; k < node.inputs.size(); ++k)
      if (node.inputs[k].spec->required && !io.values_[k]) return;
    const auto t0 = Clock::now();
    try {
      st.stage->process(io);
    } catch (const std::exception& e) {
      st.error = e.what();
    }
    st.tick_s = std::chrono::duration<double>(Clock::now() - t0).count();
    st.timing.add(st.tick_s);
  };

  std::int64_t tick = 0;
  // The stages' summed time per tick: what one core spends on a tick, whatever ran in parallel.
  auto record_tick = [&] {
    double sum = 0.0;
    for (auto& st : states) sum += std::exchange(st.tick_s, 0.0);
    result.tick_stage_s.push_back(sum);
  };
  for (; tick < limit; ++tick) {
    const double time = static_cast<double>(tick) * graph.clock.dt;
    for (std::size_t i = 0; i < n; ++i) {
      const GraphNode& node = graph.nodes[i];
      for (std::size_t k = 0; k < node.inputs.size(); ++k) {
        const InputBinding& b = node.inputs[k];
        if (b.connected && b.back_edge)
          states[i].back_values[k] = states[b.source_node].outputs[b.source_output].last;
      }
    }
    for (const auto& level : levels) {
      if (pool && level.size() > 1) {
        std::vector<std::function<void()>> tasks;
        for (std::size_t i : level) tasks.push_back([&, i] { run_node(i, tick, time); });
        pool->run_all(tasks);
      } else {
        for (std::size_t i : level) run_node(i, tick, time);
      }
      for (std::size_t i : level) {
        if (!states[i].error.empty()) {
          const GraphNode& node = graph.nodes[i];
          std::ostringstream msg;
          msg << "stage '" << node.name << "' (" << node.spec->type << ") failed at tick " << tick
              << " (t = " << time << " s): " << states[i].error;
          result.ok = false;
          result.error = msg.str();
          break;
        }
      }
      if (!result.ok) break;
    }
    record_tick();
    if (!result.ok) {
      ++tick;
      break;
    }
    std::string stop;
    for (const auto& st : states)
      if (!st.stop_reason.empty()) {
        stop = st.stop_reason;
        break;
      }
    if (!stop.empty()) {
      result.stop_reason = stop;
      ++tick;
      break;
    }
    if (options.interrupt && options.interrupt->load() != 0) {
      result.interrupted = options.interrupt->load();
      result.stop_reason = "interrupted by signal " + std::to_string(result.interrupted);
      ++tick;
      break;
    }
    // Stages fed only by latched or back-edge inputs (a vehicle, an evaluator) run every tick
    // but do not keep the run alive; the input-less sources and the stages whose spec says
    // drives_run (a mission waiting for its vehicle) do.
    bool any_source = false, all_sources_ended = true;
    for (const auto& st : states) {
      if (!st.drives_run) continue;
      any_source = true;
      if (!st.ended) all_sources_ended = false;
    }
    if (any_source && all_sources_ended) {
      result.stop_reason = "all sources ended";
      ++tick;
      break;
    }
  }
  if (result.stop_reason.empty() && result.ok)
    result.stop_reason = tick >= limit ? "clock limit reached" : "";
  result.ticks = tick;
  result.sim_time = static_cast<double>(tick) * graph.clock.dt;

  // finish() even after a failure, so that stages flush what they have.
  for (std::size_t i = 0; i < n; ++i) {
    try {
      states[i].stage->finish();
    } catch (const std::exception& e) {
      if (result.ok) {
        result.ok = false;
        result.error = "stage '" + graph.nodes[i].name + "' (" + graph.nodes[i].spec->type +
                       ") failed in finish(): " + e.what();
      }
    }
  }

  // Records in (tick, graph order, emission order): each node's list is already in tick order.
  for (std::size_t i = 0; i < n; ++i)
    result.records.insert(result.records.end(), states[i].records.begin(), states[i].records.end());
  std::stable_sort(result.records.begin(), result.records.end(),
                   [&](const MetricsRecord& a, const MetricsRecord& b) {
                     if (a.tick != b.tick) return a.tick < b.tick;
                     return graph.node_index(a.stage) < graph.node_index(b.stage);
                   });
  for (std::size_t i = 0; i < n; ++i)
    for (const auto& m : states[i].ctx->summaries)
      result.records.push_back({graph.nodes[i].name, result.ticks, result.sim_time, true, m});

  for (std::size_t i = 0; i < n; ++i) {
    const Welford& w = states[i].timing;
    StageTiming t;
    t.name = graph.nodes[i].name;
    t.type = graph.nodes[i].spec->type;
    t.calls = w.n;
    t.total_s = w.total;
    t.mean_s = w.mean;
    t.std_s = w.n > 1 ? std::sqrt(w.m2 / static_cast<double>(w.n - 1)) : 0.0;
    t.min_s = w.min;
    t.max_s = w.max;
    result.timings.push_back(t);
  }
  result.wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  return result;
}

std::string format_timing_table(const RunResult& r) {
  std::size_t wn = 5, wt = 4;
  for (const auto& t : r.timings) {
    wn = std::max(wn, t.name.size());
    wt = std::max(wt, t.type.size());
  }
  std::ostringstream s;
  s << std::left << std::setw(static_cast<int>(wn)) << "stage" << "  " << std::setw(static_cast<int>(wt)) << "type"
    << std::right << std::setw(8) << "calls" << std::setw(12) << "total ms" << std::setw(11) << "mean ms"
    << std::setw(11) << "std ms" << std::setw(11) << "min ms" << std::setw(11) << "max ms" << "\n";
  s << std::fixed << std::setprecision(3);
  for (const auto& t : r.timings) {
    s << std::left << std::setw(static_cast<int>(wn)) << t.name << "  " << std::setw(static_cast<int>(wt)) << t.type
      << std::right << std::setw(8) << t.calls << std::setw(12) << t.total_s * 1e3 << std::setw(11)
      << t.mean_s * 1e3 << std::setw(11) << t.std_s * 1e3 << std::setw(11) << t.min_s * 1e3
      << std::setw(11) << t.max_s * 1e3 << "\n";
  }
  if (const TickTiming tt = tick_timing(r); tt.ticks > 0)
    s << "per tick, the stages summed (one core): mean " << tt.mean_s * 1e3 << " ms, median " << tt.median_s * 1e3
      << " ms, p90 " << tt.p90_s * 1e3 << " ms, max " << tt.max_s * 1e3 << " ms over " << tt.ticks << " ticks\n";
  return s.str();
}

TickTiming tick_timing(const RunResult& r) {
  TickTiming t;
  if (r.tick_stage_s.empty()) return t;
  std::vector<double> v = r.tick_stage_s;
  std::sort(v.begin(), v.end());
  t.ticks = static_cast<std::int64_t>(v.size());
  double sum = 0.0;
  for (double x : v) sum += x;
  t.mean_s = sum / static_cast<double>(v.size());
  t.median_s = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  t.p90_s = v[std::min(v.size() - 1, static_cast<std::size_t>(std::ceil(0.9 * static_cast<double>(v.size()))) - 1)];
  t.max_s = v.back();
  return t;
}

namespace {
// Values named "ms" or "*_ms" are wall-clock durations: they go to the timing file, so that
// the metrics file stays byte-identical between runs of the same config.
bool is_wall_clock_key(const std::string& k) {
  return k == "ms" || (k.size() > 3 && k.compare(k.size() - 3, 3, "_ms") == 0);
}

nlohmann::ordered_json record_json(const MetricsRecord& r) {
  nlohmann::ordered_json j;
  j["stage"] = r.stage;
  j["tick"] = r.tick;
  j["time"] = r.time;
  if (r.summary) j["summary"] = true;
  nlohmann::ordered_json values = nlohmann::ordered_json::object();
  for (const auto& [k, v] : r.metrics->values)
    if (!is_wall_clock_key(k)) values[k] = v;  // NaN/inf become null
  j["values"] = values;
  if (!r.metrics->labels.empty()) {
    nlohmann::ordered_json labels = nlohmann::ordered_json::object();
    for (const auto& [k, v] : r.metrics->labels) labels[k] = v;
    j["labels"] = labels;
  }
  return j;
}
}  // namespace

std::string metrics_json(const Graph& graph, const RunResult& r) {
  nlohmann::ordered_json j;
  j["augplan_version"] = kFrameworkVersion;
  j["pipeline"] = graph.file.filename().string();
  j["seed"] = graph.seed;
  j["status"] = r.interrupted ? "interrupted" : r.ok ? "ok" : "failed";
  if (!r.ok) j["error"] = r.error;
  j["ticks"] = r.ticks;
  j["sim_time"] = r.sim_time;
  j["stop_reason"] = r.stop_reason;
  nlohmann::ordered_json records = nlohmann::ordered_json::array();
  for (const auto& rec : r.records) records.push_back(record_json(rec));
  j["records"] = records;
  return j.dump(2) + "\n";
}

std::string timing_json(const RunResult& r) {
  nlohmann::ordered_json j;
  j["wall_s"] = r.wall_s;
  j["ticks"] = r.ticks;
  nlohmann::ordered_json stages = nlohmann::ordered_json::array();
  for (const auto& t : r.timings)
    stages.push_back({{"stage", t.name}, {"type", t.type}, {"calls", t.calls},
                      {"total_s", t.total_s}, {"mean_s", t.mean_s}, {"std_s", t.std_s},
                      {"min_s", t.min_s}, {"max_s", t.max_s}});
  j["stages"] = stages;
  const TickTiming tt = tick_timing(r);
  j["per_tick"] = {{"ticks", tt.ticks}, {"mean_s", tt.mean_s}, {"median_s", tt.median_s}, {"p90_s", tt.p90_s},
                   {"max_s", tt.max_s}};
  // Wall-clock values reported by stages in their metrics: mean and max per stage and key.
  std::map<std::pair<std::string, std::string>, std::vector<double>> reported;
  for (const auto& rec : r.records)
    if (!rec.summary)
      for (const auto& [k, v] : rec.metrics->values)
        if (is_wall_clock_key(k)) reported[{rec.stage, k}].push_back(v);
  nlohmann::ordered_json reported_json = nlohmann::ordered_json::array();
  for (const auto& [key, values] : reported) {
    std::vector<double> sorted = values;
    std::sort(sorted.begin(), sorted.end());
    double sum = 0;
    for (double v : sorted) sum += v;
    reported_json.push_back({{"stage", key.first}, {"key", key.second}, {"n", sorted.size()},
                             {"mean", sum / static_cast<double>(sorted.size())},
                             {"median", sorted[sorted.size() / 2]}, {"max", sorted.back()}});
  }
  j["reported_ms"] = reported_json;
  return j.dump(2) + "\n";
}

}  // namespace augplan
