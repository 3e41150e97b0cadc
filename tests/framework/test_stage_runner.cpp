// augplan::testing::StageRunner: one stage built from its spec and C++ parameters, fed, ticked
// and read back — with the runtime's validation, lifecycle and error messages.
#include <catch2/catch.hpp>

#include "augplan/messages.hpp"
#include "augplan/param_set.hpp"
#include "augplan/ports.hpp"
#include "augplan/diagnostics.hpp"
#include "augplan/testing/stage_runner.hpp"
#include "augplan_test_support.hpp"
#include "plugins/test_number.hpp"

using namespace augplan;
using augplan::testkit::TestNumber;
using augplan::testing::StageRunner;
using augplan::testing::StageSetup;
using Catch::Matchers::Contains;

namespace {

// A stage written as a plugin would be: out = gain * in + offset (offset latched, optional),
// one metrics record per call, a summary from finish().
struct GainParams {
  double gain = 1.0;
  std::string label = "a";
  void validate() const {
    if (gain == 3.0) throw ParamError("gain", "3 is unlucky");
  }
};
const ParamSet<GainParams>& gain_params() {
  static const ParamSet<GainParams> set = ParamSet<GainParams>()
      .bind("gain", &GainParams::gain).range(0, 10).describe("multiplier")
      .bind("label", &GainParams::label).one_of({"a", "b"}).describe("a label");
  return set;
}
constexpr Input<TestNumber> kIn{"in"};
constexpr Input<TestNumber> kOffset{"offset"};
constexpr Output<TestNumber> kOut{"out"};
constexpr Output<Metrics> kMetrics{"metrics"};

class Gain final : public Stage {
 public:
  explicit Gain(StageContext& ctx) : ctx_(ctx), p_(gain_params().read(ctx.params())) {}
  void process(Io& io) override {
    auto in = kIn(io);
    if (in->value < 0) throw std::runtime_error("negative input");
    auto offset = kOffset(io);
    auto out = io.make<TestNumber>();
    out->value = p_.gain * in->value + (offset ? offset->value : 0.0);
    sum_ += out->value;
    kOut.emit(io, out);
    auto m = io.make<Metrics>();
    m->set("out", out->value).set("time", io.time()).set("noise", ctx_.rng().normal(0.0, 1.0));
    kMetrics.emit(io, m);
  }
  void finish() override {
    Metrics m;
    m.set("sum", sum_);
    ctx_.report(m);
  }

 private:
  StageContext& ctx_;
  GainParams p_;
  double sum_ = 0;
};

StageSpec gain_spec() {
  StageSpec s = StageSpec::of<Gain>("harness_test.gain", "out = gain * in + offset");
  s.inputs = {kIn.declare("value"), kOffset.latched("added to every output", false)};
  s.outputs = {kOut.declare("gain * in + offset"), kMetrics.declare("out, time, noise")};
  add_params(s, gain_params());
  return s;
}

std::shared_ptr<const TestNumber> number(double v) {
  auto n = std::make_shared<TestNumber>();
  n->value = v;
  return n;
}

std::string setup_error(const StageSetup& setup) {
  try {
    StageRunner runner(setup);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string test_plugins() { return AUGPLAN_BINARY_DIR "/test_plugins/good"; }

}  // namespace

TEST_CASE("stage runner: typed outputs, latched inputs, metrics and summaries", "[framework][harness]") {
  StageRunner runner(StageSetup(gain_spec()).param("gain", 2.5).seed(4));
  CHECK(runner.name() == "harness_test_gain");

  runner.feed(kIn, number(2.0));
  const auto& t0 = runner.tick();
  CHECK(t0.ran);
  CHECK(t0.tick == 0);
  REQUIRE(runner.output(kOut));
  CHECK(runner.output(kOut)->value == 5.0);
  CHECK(runner.output(kOut)->stamp == 0.0);

  // No packet on the required, non-latched input: the stage is not called.
  CHECK_FALSE(runner.tick().ran);
  CHECK_FALSE(runner.output(kOut));

  // The latched offset holds from the tick it was fed.
  runner.feed(kOffset, number(1.0));
  runner.feed(kIn, number(4.0));
  CHECK(runner.tick(0.5).ran);
  CHECK(runner.output(kOut)->value == 11.0);
  CHECK(runner.output(kOut)->stamp == 0.5);
  runner.feed(kIn, TestNumber{});  // a copy of a value
  runner.tick();
  CHECK(runner.output(kOut)->value == 1.0);
  CHECK(runner.ticks() == 4);

  std::vector<double> outs;
  for (const auto& o : runner.outputs(kOut)) outs.push_back(o->value);
  CHECK(outs == std::vector<double>{5.0, 11.0, 1.0});

  const auto metrics = runner.metrics();
  REQUIRE(metrics.size() == 3);
  CHECK(metrics[1].tick == 2);
  CHECK(metrics[1].port == "metrics");
  CHECK(*metrics[1].metrics->value("time") == 0.5);
  CHECK(*runner.metric("out") == 1.0);

  const auto& result = runner.finish();
  CHECK(result.ok);
  CHECK(result.ticks == 4);
  CHECK(*runner.metric("sum") == 17.0);
  CHECK(runner.metrics().back().summary);
  CHECK_THROWS_AS(runner.tick(), std::logic_error);
}

TEST_CASE("stage runner: the stage's generator is seeded as in a pipeline", "[framework][harness]") {
  const auto noise = [](std::uint64_t seed, const std::string& name) {
    StageRunner runner(StageSetup(gain_spec()).seed(seed).name(name));
    runner.feed(kIn, number(1.0));
    runner.tick();
    return *runner.metric("noise");
  };
  CHECK(noise(1, "g") == noise(1, "g"));
  CHECK(noise(1, "g") != noise(2, "g"));
  CHECK(noise(1, "g") != noise(1, "h"));
  CHECK(noise(1, "g") == Rng(derive_seed(1, "g")).normal(0.0, 1.0));
}

TEST_CASE("stage runner: misspelled or bad parameters are located errors naming stage and key", "[framework][harness]") {
  const std::string unknown = setup_error(StageSetup(gain_spec()).param("gian", 2.0));
  CHECK_THAT(unknown, Contains("<stage setup>") && Contains("stage 'harness_test_gain'") &&
                          Contains("unknown parameter 'gian'") && Contains("did you mean 'gain'?"));
  CHECK_THAT(setup_error(StageSetup(gain_spec()).param("gain", 20)),
             Contains("key 'params.gain'") && Contains("value 20 is out of range [0, 10]"));
  CHECK_THAT(setup_error(StageSetup(gain_spec()).param("gain", "big")), Contains("expected a number"));
  CHECK_THAT(setup_error(StageSetup(gain_spec()).param("label", "c")), Contains("'c' is not one of: a, b"));
  // validate() runs in the constructor: the runtime reports it at the parameter.
  CHECK_THAT(setup_error(StageSetup(gain_spec()).param("gain", 3)),
             Contains("stage 'harness_test_gain'") && Contains("key 'params.gain'") && Contains("3 is unlucky"));
  // A required parameter (test.params from the test plugin: 'data' is optional, so use a spec).
  StageSpec required = gain_spec();
  required.params.push_back(ParamSpec::required("size", ParamType::Double).describe("a size"));
  CHECK_THAT(setup_error(StageSetup(required)), Contains("missing required parameter 'size'"));
}

TEST_CASE("stage runner: misspelled ports are errors naming the stage and the port", "[framework][harness]") {
  CHECK_THAT(setup_error(StageSetup(gain_spec()).input_type<TestNumber>("ofset")),
             Contains("stage 'harness_test_gain'") && Contains("unknown input port 'ofset'") &&
                 Contains("did you mean 'offset'?"));
  StageRunner runner{StageSetup(gain_spec())};
  CHECK_THROWS_WITH(runner.feed("inn", number(1)), Contains("stage 'harness_test_gain' (harness_test.gain) has no input 'inn'") &&
                                                     Contains("did you mean 'in'?"));
  CHECK_THROWS_WITH(runner.output<TestNumber>("oot"), Contains("has no output 'oot'") && Contains("did you mean 'out'?"));
  CHECK_THROWS_WITH(runner.feed("in", std::make_shared<Goal>()), Contains("takes test.TestNumber, not Goal"));
  runner.feed(kIn, number(1));
  CHECK_THROWS_WITH(runner.feed(kIn, number(2)), Contains("already fed"));
  runner.tick();
  CHECK_THROWS_WITH(runner.output<Goal>("out"), Contains("carries test.TestNumber, read as Goal"));
  StageRunner without(StageSetup(gain_spec()).unconnected("offset"));
  CHECK_THROWS_WITH(without.feed(kOffset, number(1)), Contains("left unconnected"));
}

TEST_CASE("stage runner: a throwing stage fails the tick with the runtime's message, finish still runs", "[framework][harness]") {
  StageRunner runner(StageSetup(gain_spec()).name("amp"));
  runner.feed(kIn, number(1));
  runner.tick();
  runner.feed(kIn, number(-1));
  CHECK_THROWS_WITH(runner.tick(), Contains("stage 'amp' (harness_test.gain) failed at tick 1") &&
                                       Contains("negative input"));
  CHECK(runner.stopped());
  CHECK_THROWS_AS(runner.tick(), std::logic_error);
  const auto& r = runner.finish();
  CHECK_FALSE(r.ok);
  CHECK(*runner.metric("sum") == 1.0);  // finish() reported
}

TEST_CASE("stage runner: stages from the plugin registry, request_stop and construction errors", "[framework][harness]") {
  // test.latched_sum from the test plugin: out = trigger + held.
  StageRunner sum(StageSetup("test.latched_sum").plugin_path(test_plugins()));
  sum.feed("held", number(10));
  sum.feed("trigger", number(1));
  sum.tick();
  CHECK(sum.output<TestNumber>("out")->value == 11);
  sum.feed("trigger", number(2));
  sum.tick();
  CHECK(sum.output<TestNumber>("out")->value == 12);

  // test.stopper ends the run at tick 2: the third tick is the last.
  StageRunner stopper(StageSetup("test.stopper").param("at_tick", 2).plugin_path(test_plugins()));
  stopper.tick_n(3);
  CHECK(stopper.stopped());
  CHECK(stopper.stop_reason() == "stopper reached its tick");
  CHECK_THROWS_AS(stopper.tick(), std::logic_error);
  CHECK(stopper.finish().ok);

  CHECK_THAT(setup_error(StageSetup("test.fail").param("fail_on_start", true).plugin_path(test_plugins())),
             Contains("stage 'test_fail'") && Contains("failed to start"));
  CHECK_THAT(setup_error(StageSetup("test.latched_sun").plugin_path(test_plugins())),
             Contains("unknown stage type 'test.latched_sun'") && Contains("did you mean 'test.latched_sum'?"));
}

TEST_CASE("stage runner: the same packets give what the stage gives in a pipeline", "[framework][harness]") {
  // Pipeline: counter (0, 1, 2) -> noise (seeded by the pipeline seed and its name) -> metrics.
  const Graph g = test::build_text(R"(
seed: 11
stages:
  src: {type: test.counter, params: {count: 3}}
  noise: {type: test.noise, params: {sigma: 0.5}, inputs: {in: src.value}}
  report: {type: test.to_metrics, params: {key: v}, inputs: {in: noise.out}}
)");
  const RunResult r = run_graph(g);
  REQUIRE(r.ok);
  std::vector<double> pipeline;
  for (const auto& rec : r.records)
    if (!rec.summary) pipeline.push_back(*rec.metrics->value("v"));
  REQUIRE(pipeline.size() == 3);

  StageRunner noise(StageSetup("test.noise").name("noise").seed(11).param("sigma", 0.5).plugin_path(test_plugins()));
  std::vector<double> harness;
  for (int k = 0; k < 3; ++k) {
    noise.feed("in", number(k));
    noise.tick();
    harness.push_back(noise.output<TestNumber>("out")->value);
  }
  CHECK(harness == pipeline);
}
