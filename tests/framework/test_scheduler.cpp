// The scheduler: back edges, rates, latching, end of stream, stop, failures, determinism.
#include <catch2/catch.hpp>

#include "augplan_test_support.hpp"

using namespace augplan;

namespace {
std::vector<double> values_of(const RunResult& r, const std::string& stage, const std::string& key) {
  std::vector<double> out;
  for (const auto& rec : r.records)
    if (rec.stage == stage && !rec.summary)
      if (auto v = rec.metrics->value(key)) out.push_back(*v);
  return out;
}
std::vector<std::int64_t> ticks_of(const RunResult& r, const std::string& stage) {
  std::vector<std::int64_t> out;
  for (const auto& rec : r.records)
    if (rec.stage == stage && !rec.summary) out.push_back(rec.tick);
  return out;
}
}  // namespace

TEST_CASE("a back edge carries the previous tick's packet over many ticks", "[scheduler]") {
  const Graph g = test::build_text(R"(
clock: {dt: 0.25}
stages:
  counter: {type: test.counter, params: {start: 1, step: 1, count: 500}}
  acc:
    type: test.accumulate
    inputs: {in: counter.value, prev: acc.out~}
  out: {type: test.to_metrics, inputs: {in: acc.out}, params: {key: sum}}
)");
  const RunResult r = run_graph(g);
  REQUIRE(r.ok);
  const auto sums = values_of(r, "out", "sum");
  REQUIRE(sums.size() == 500);
  for (std::size_t k = 0; k < sums.size(); ++k) {
    const double n = static_cast<double>(k + 1);
    REQUIRE(sums[k] == n * (n + 1) / 2);  // 1, 3, 6, 10, ...
  }
  CHECK(r.ticks == 501);  // the counter ends in tick 500
  CHECK(r.stop_reason == "all sources ended");
  CHECK(r.sim_time == Approx(501 * 0.25));
}

TEST_CASE("a loop closed by a back edge through two stages", "[scheduler]") {
  // x_k = 1 + 0.5 * x_{k-1}, x_0 = 1  =>  x_k = 2 - 2^-k
  const Graph g = test::build_text(R"(
stages:
  counter: {type: test.counter, params: {start: 1, step: 0, count: 40}}
  acc:
    type: test.accumulate
    inputs: {in: counter.value, prev: {from: half.out, back_edge: true}}
  half: {type: test.scale, inputs: {in: acc.out}, params: {factor: 0.5}}
  out: {type: test.to_metrics, inputs: {in: acc.out}}
)");
  const RunResult r = run_graph(g);
  REQUIRE(r.ok);
  const auto x = values_of(r, "out", "value");
  REQUIRE(x.size() == 40);
  for (std::size_t k = 0; k < x.size(); ++k) REQUIRE(x[k] == Approx(2.0 - std::pow(0.5, k)).epsilon(1e-12));
}

TEST_CASE("serial and parallel runs give byte-identical metrics, the seed matters", "[scheduler][determinism]") {
  const std::string yaml = R"(
seed: 42
stages:
  counter: {type: test.counter, params: {count: 300}}
  n1: {type: test.noise, inputs: {in: counter.value}, params: {sigma: 1.0}}
  n2: {type: test.noise, inputs: {in: counter.value}, params: {sigma: 2.0}}
  n3: {type: test.noise, inputs: {in: counter.value}, params: {sigma: 3.0}}
  s12: {type: test.add, inputs: {a: n1.out, b: n2.out}}
  s123: {type: test.add, inputs: {a: s12.sum, b: n3.out}}
  m1: {type: test.to_metrics, inputs: {in: n1.out}, params: {key: n1}}
  m2: {type: test.to_metrics, inputs: {in: n2.out}, params: {key: n2}}
  m: {type: test.to_metrics, inputs: {in: s123.sum}, params: {key: total}}
)";
  const Graph g = test::build_text(yaml);
  RunOptions serial, parallel;
  parallel.threads = 4;
  const std::string a = metrics_json(g, run_graph(g, serial));
  const std::string b = metrics_json(g, run_graph(g, parallel));
  const std::string c = metrics_json(g, run_graph(g, parallel));
  CHECK(a == b);
  CHECK(b == c);
  CHECK(a.size() > 10000);
  const Graph other = test::build_text(yaml, {"seed=43"});
  CHECK(metrics_json(other, run_graph(other)) != a);
  // Noise statistics prove the generator is really used: sigma 2 -> std of n2 - value near 2.
  const RunResult r = run_graph(g);
  const auto n2 = values_of(r, "m2", "n2");
  double sum = 0, sq = 0;
  for (std::size_t k = 0; k < n2.size(); ++k) {
    const double e = n2[k] - static_cast<double>(k);
    sum += e;
    sq += e * e;
  }
  const double mean = sum / n2.size();
  CHECK(std::sqrt(sq / n2.size() - mean * mean) == Approx(2.0).margin(0.25));
}

TEST_CASE("rates, latched inputs and clock duration", "[scheduler]") {
  const Graph g = test::build_text(R"(
clock: {dt: 0.1, duration: 3.0}
stages:
  slow: {type: test.counter, rate: 2, params: {count: 0}}
  once: {type: test.counter, params: {start: 100, count: 1}}
  sum:
    type: test.latched_sum
    inputs: {trigger: slow.value, held: once.value}
  out: {type: test.to_metrics, inputs: {in: sum.out}}
)");
  const RunResult r = run_graph(g);
  REQUIRE(r.ok);
  CHECK(r.ticks == 30);
  CHECK(r.stop_reason == "clock limit reached");
  CHECK(ticks_of(r, "out") == std::vector<std::int64_t>{0, 5, 10, 15, 20, 25});
  CHECK(values_of(r, "out", "value") == std::vector<double>{100, 101, 102, 103, 104, 105});
}

TEST_CASE("request_stop ends the run after the tick, --ticks limits it", "[scheduler]") {
  const Graph g = test::build_text(R"(
stages:
  counter: {type: test.counter, params: {count: 0}}
  stop: {type: test.stopper, params: {at_tick: 7}}
  out: {type: test.to_metrics, inputs: {in: counter.value}}
)");
  const RunResult r = run_graph(g);
  CHECK(r.ticks == 8);
  CHECK(r.stop_reason == "stopper reached its tick");
  CHECK(values_of(r, "out", "value").size() == 8);
  RunOptions o;
  o.max_ticks = 3;
  CHECK(run_graph(g, o).ticks == 3);
}

TEST_CASE("a failing stage ends the run but keeps every result so far", "[scheduler]") {
  const Graph g = test::build_text(R"(
clock: {dt: 0.5}
stages:
  counter: {type: test.counter, params: {count: 0}}
  fail: {type: test.fail, inputs: {in: counter.value}, params: {at_tick: 3}}
  out: {type: test.to_metrics, inputs: {in: fail.out}}
)");
  const RunResult r = run_graph(g);
  CHECK_FALSE(r.ok);
  CHECK(r.error == "stage 'fail' (test.fail) failed at tick 3 (t = 1.5 s): deliberate failure");
  CHECK(values_of(r, "out", "value") == std::vector<double>{0, 1, 2});
  // finish() still ran: the summary record is there.
  REQUIRE(!r.records.empty());
  CHECK(r.records.back().summary);
  CHECK(r.records.back().metrics->value("count") == 3.0);
  const std::string json = metrics_json(g, r);
  CHECK(json.find("\"status\": \"failed\"") != std::string::npos);
  CHECK(json.find("deliberate failure") != std::string::npos);
}

TEST_CASE("a stage that refuses to start is reported at its parameter", "[scheduler]") {
  const Graph g = test::build_text("stages:\n  p: {type: test.params, params: {name: x, count: 13}}\n");
  try {
    run_graph(g);
    FAIL("expected a ConfigError");
  } catch (const ConfigError& e) {
    const Diagnostic& d = e.diagnostics().front();
    CHECK(d.message == "13 is rejected by the stage itself");
    CHECK(d.key == "params.count");
    CHECK(d.where.line == 2);
    CHECK(d.where.column == 51);
  }
  const Graph h = test::build_text(R"(
stages:
  counter: {type: test.counter}
  fail: {type: test.fail, inputs: {in: counter.value}, params: {fail_on_start: true}}
)");
  CHECK_THROWS_WITH(run_graph(h), Catch::EndsWith("pipeline.yaml:4:9: stage 'fail': stage test.fail failed to start: "
                                  "refusing to start (fail_on_start)"));
}

TEST_CASE("the timing table lists every stage with its call count", "[scheduler]") {
  const Graph g = test::build_text(R"(
stages:
  counter: {type: test.counter, params: {count: 20}}
  out: {type: test.to_metrics, inputs: {in: counter.value}}
)");
  const RunResult r = run_graph(g);
  REQUIRE(r.timings.size() == 2);
  CHECK(r.timings[0].name == "counter");
  CHECK(r.timings[0].calls == 21);  // 20 values + the call that ends the stream
  CHECK(r.timings[1].calls == 20);
  CHECK(r.timings[1].min_s <= r.timings[1].mean_s);
  CHECK(r.timings[1].mean_s <= r.timings[1].max_s);
  const std::string table = format_timing_table(r);
  CHECK(table.find("test.to_metrics") != std::string::npos);
  CHECK(table.find("mean ms") != std::string::npos);
  CHECK(timing_json(r).find("\"calls\": 20") != std::string::npos);
  // One summed time per tick: the stages' process() times of that tick.
  REQUIRE(static_cast<std::int64_t>(r.tick_stage_s.size()) == r.ticks);
  double summed = 0.0;
  for (double t : r.tick_stage_s) summed += t;
  CHECK(summed == Approx(r.timings[0].total_s + r.timings[1].total_s).epsilon(1e-9));
  CHECK(table.find("per tick, the stages summed (one core): mean ") != std::string::npos);
  CHECK(timing_json(r).find("\"per_tick\": {\n    \"ticks\": 21,") != std::string::npos);
}

TEST_CASE("per-tick timing: mean, median, p90 and max of the summed stage times", "[scheduler]") {
  RunResult r;
  CHECK(tick_timing(r).ticks == 0);
  r.tick_stage_s = {0.004, 0.001, 0.003, 0.002};
  TickTiming t = tick_timing(r);
  CHECK(t.ticks == 4);
  CHECK(t.mean_s == Approx(0.0025));
  CHECK(t.median_s == Approx(0.0025));  // even count: the middle two averaged
  CHECK(t.p90_s == Approx(0.004));      // the 4th of 4 (ceil(0.9 * 4) = 4)
  CHECK(t.max_s == Approx(0.004));
  r.tick_stage_s = {0.003, 0.001, 0.002};
  t = tick_timing(r);
  CHECK(t.median_s == Approx(0.002));
  CHECK(t.p90_s == Approx(0.003));
}

TEST_CASE("graph order is topological with file order for ties, levels mark parallel stages", "[scheduler]") {
  const Graph g = test::build_text(R"(
stages:
  m: {type: test.to_metrics, inputs: {in: b.out}}
  b: {type: test.scale, inputs: {in: a.value}}
  a: {type: test.counter}
  c: {type: test.scale, inputs: {in: a.value}}
)");
  std::vector<std::string> names;
  for (const auto& n : g.nodes) names.push_back(n.name);
  CHECK(names == std::vector<std::string>{"a", "b", "m", "c"});
  CHECK(g.nodes[g.node_index("b")].level == g.nodes[g.node_index("c")].level);
  CHECK(to_dot(g).find("\"a\" -> \"b\" [label=\"value -> in\"]") != std::string::npos);
}

TEST_CASE("stages fed only by latched inputs run every tick but do not keep the run alive", "[scheduler]") {
  const Graph g = test::build_text(R"(
stages:
  counter: {type: test.counter, params: {start: 5, count: 3}}
  watch: {type: test.watch, inputs: {in: counter.value}}
)");
  const RunResult r = run_graph(g);
  REQUIRE(r.ok);
  CHECK(r.ticks == 4);  // the counter ends in tick 3
  CHECK(r.stop_reason == "all sources ended");
  CHECK(values_of(r, "watch", "seen") == std::vector<double>{5, 6, 7, 7});
  // Wall-clock values (*_ms) stay out of the metrics file and go to the timing file.
  const std::string metrics = metrics_json(g, r);
  CHECK(metrics.find("work_ms") == std::string::npos);
  CHECK(metrics.find("\"seen\": 7") != std::string::npos);
  const std::string timing = timing_json(r);
  INFO(timing);
  CHECK(timing.find("\"key\": \"work_ms\"") != std::string::npos);
  CHECK(timing.find("\"max\": 0.8") != std::string::npos);  // 0.5 + t at t = 0.3 s (dt 0.1)
}

TEST_CASE("a stage whose spec drives the run keeps it alive though it has inputs", "[scheduler]") {
  const Graph g = test::build_text(R"(
stages:
  counter: {type: test.counter, params: {start: 5, count: 3}}
  watch: {type: test.watch, inputs: {in: counter.value}}
  waiter: {type: test.waiter, inputs: {in: counter.value}, params: {end_tick: 6}}
)");
  const RunResult r = run_graph(g);
  REQUIRE(r.ok);
  CHECK(r.ticks == 7);  // the counter ended in tick 3; the waiter in tick 6
  CHECK(r.stop_reason == "all sources ended");
  CHECK(values_of(r, "watch", "seen").size() == 7);
}
