// augplan_testkit: small stages for framework tests and benchmarks (never installed).
#include <stdexcept>

#include "augplan/messages.hpp"
#include "augplan/plugin.hpp"
#include "test_number.hpp"

namespace augplan::testkit {
namespace {

std::shared_ptr<TestNumber> number(const Io& io, double v) {
  auto m = io.make<TestNumber>();
  m->value = v;
  return m;
}

class Counter final : public Stage {
 public:
  explicit Counter(StageContext& ctx)
      : value_(ctx.params().real("start")), step_(ctx.params().real("step")),
        count_(ctx.params().integer("count")) {}
  void process(Io& io) override {
    if (count_ > 0 && emitted_ >= count_) {
      io.end_of_stream();
      return;
    }
    io.emit<TestNumber>("value", number(io, value_));
    value_ += step_;
    ++emitted_;
  }

 private:
  double value_, step_;
  std::int64_t count_, emitted_ = 0;
};

class Add final : public Stage {
 public:
  explicit Add(StageContext&) {}
  void process(Io& io) override {
    io.emit<TestNumber>("sum", number(io, io.input<TestNumber>("a")->value + io.input<TestNumber>("b")->value));
  }
};

class Scale final : public Stage {
 public:
  explicit Scale(StageContext& ctx) : factor_(ctx.params().real("factor")) {}
  void process(Io& io) override {
    auto in = io.input<TestNumber>("in");
    if (factor_ == 1.0) {
      io.emit<TestNumber>("out", in);  // pass the packet through unchanged (zero-copy)
      return;
    }
    io.emit<TestNumber>("out", number(io, in->value * factor_));
  }

 private:
  double factor_;
};

class Noise final : public Stage {
 public:
  explicit Noise(StageContext& ctx) : ctx_(ctx), sigma_(ctx.params().real("sigma")) {}
  void process(Io& io) override {
    io.emit<TestNumber>("out", number(io, io.input<TestNumber>("in")->value + ctx_.rng().normal(0.0, sigma_)));
  }

 private:
  StageContext& ctx_;
  double sigma_;
};

// out = in + prev, where prev arrives over a back edge (previous tick's out).
class Accumulate final : public Stage {
 public:
  explicit Accumulate(StageContext&) {}
  void process(Io& io) override {
    auto prev = io.input<TestNumber>("prev");
    io.emit<TestNumber>("out", number(io, io.input<TestNumber>("in")->value + (prev ? prev->value : 0.0)));
  }
};

class ToMetrics final : public Stage {
 public:
  explicit ToMetrics(StageContext& ctx) : ctx_(ctx), key_(ctx.params().str("key")) {}
  void process(Io& io) override {
    auto m = io.make<Metrics>();
    m->set(key_, io.input<TestNumber>("in")->value);
    if (auto extra = io.input<TestNumber>("extra")) m->set(key_ + "_extra", extra->value);
    sum_ += io.input<TestNumber>("in")->value;
    ++n_;
    io.emit<Metrics>("metrics", m);
  }
  void finish() override {
    Metrics s;
    s.set("count", static_cast<double>(n_)).set("sum", sum_).label("stage", ctx_.name());
    ctx_.report(s);
  }

 private:
  StageContext& ctx_;
  std::string key_;
  double sum_ = 0;
  std::int64_t n_ = 0;
};

class Fail final : public Stage {
 public:
  explicit Fail(StageContext& ctx)
      : at_(ctx.params().integer("at_tick")), above_(ctx.params().real("when_above")),
        crash_(ctx.params().boolean("crash")) {
    if (ctx.params().boolean("fail_on_start")) throw std::runtime_error("refusing to start (fail_on_start)");
  }
  void process(Io& io) override {
    if (io.tick() >= at_) throw std::runtime_error("deliberate failure");
    const auto in = io.input<TestNumber>("in");
    if (in && in->value > above_) {
      if (crash_) std::abort();  // a real crash (SIGABRT), not an exception the runtime catches
      throw std::runtime_error("deliberate failure: value above when_above");
    }
    io.emit<TestNumber>("out", in);
  }

 private:
  std::int64_t at_;
  double above_;
  bool crash_;
};

class Stopper final : public Stage {
 public:
  explicit Stopper(StageContext& ctx) : at_(ctx.params().integer("at_tick")) {}
  void process(Io& io) override {
    if (io.tick() >= at_) io.request_stop("stopper reached its tick");
  }

 private:
  std::int64_t at_;
};

class GoalSource final : public Stage {
 public:
  explicit GoalSource(StageContext&) {}
  void process(Io& io) override { io.emit<Goal>("goal", io.make<Goal>()); }
};

class HandleSource final : public Stage {
 public:
  explicit HandleSource(StageContext&) {}
  void process(Io& io) override { io.emit<MapHandle>("map", io.make<MapHandle>()); }
};

// Accepts every parameter type, for validation tests.
class AllParams final : public Stage {
 public:
  explicit AllParams(StageContext& ctx) {
    if (ctx.params().integer("count") == 13) throw ParamError("count", "13 is rejected by the stage itself");
  }
  void process(Io&) override {}
};

// Reads a latched value and a trigger: out = trigger + latched.
class LatchedSum final : public Stage {
 public:
  explicit LatchedSum(StageContext&) {}
  void process(Io& io) override {
    io.emit<TestNumber>("out", number(io, io.input<TestNumber>("trigger")->value + io.input<TestNumber>("held")->value));
  }
};

// Watches a latched value every tick; reports a (fake) wall-clock figure too.
class Watch final : public Stage {
 public:
  explicit Watch(StageContext&) {}
  void process(Io& io) override {
    auto m = io.make<Metrics>();
    m->set("seen", io.input<TestNumber>("in")->value).set("work_ms", 0.5 + io.time());
    io.emit<Metrics>("metrics", m);
  }
};

/// Has a latched input but drives the run: ends its stream at tick `end_tick`.
class Waiter final : public Stage {
 public:
  explicit Waiter(StageContext& ctx) : end_tick_(ctx.params().integer("end_tick")) {}
  void process(Io& io) override {
    if (io.tick() >= end_tick_) io.end_of_stream();
  }

 private:
  std::int64_t end_tick_;
};

}  // namespace
}  // namespace augplan::testkit

AUGPLAN_PLUGIN("augplan_testkit", "0.1.0") {
  using namespace augplan;
  using namespace augplan::testkit;
  registry.add(StageSpec::of<Counter>("test.counter", "Emits start, start+step, ... then ends.")
                   .output<TestNumber>("value", "the count")
                   .param(ParamSpec::real("start", 0.0).describe("first value"))
                   .param(ParamSpec::real("step", 1.0).describe("increment"))
                   .param(ParamSpec::integer("count", 10).at_least(0).describe("values to emit (0 = forever)")));
  registry.add(StageSpec::of<Add>("test.add", "sum = a + b")
                   .input<TestNumber>("a", "first")
                   .input<TestNumber>("b", "second")
                   .output<TestNumber>("sum", "a + b"));
  registry.add(StageSpec::of<Scale>("test.scale", "out = factor * in (factor 1 passes the packet through)")
                   .input<TestNumber>("in", "value")
                   .output<TestNumber>("out", "scaled value")
                   .param(ParamSpec::real("factor", 1.0).range(-1e6, 1e6).describe("multiplier")));
  registry.add(StageSpec::of<Noise>("test.noise", "out = in + N(0, sigma) from the stage's seeded RNG")
                   .input<TestNumber>("in", "value")
                   .output<TestNumber>("out", "noisy value")
                   .param(ParamSpec::real("sigma", 1.0).at_least(0).describe("noise standard deviation")));
  registry.add(StageSpec::of<Accumulate>("test.accumulate", "out = in + prev (prev: back edge)")
                   .input<TestNumber>("in", "value")
                   .optional_input<TestNumber>("prev", "previous output")
                   .output<TestNumber>("out", "running sum"));
  registry.add(StageSpec::of<ToMetrics>("test.to_metrics", "Turns numbers into metrics records")
                   .input<TestNumber>("in", "value")
                   .optional_input<TestNumber>("extra", "second value")
                   .output<Metrics>("metrics", "record {key: value}")
                   .param(ParamSpec::string("key", "value").describe("metric name")));
  registry.add(StageSpec::of<Fail>("test.fail", "Passes values through, then throws")
                   .input<TestNumber>("in", "value")
                   .output<TestNumber>("out", "value")
                   .param(ParamSpec::integer("at_tick", 3).describe("tick at which to throw"))
                   .param(ParamSpec::real("when_above", 1e300).describe("also throw at the first input value above this"))
                   .param(ParamSpec::boolean("crash", false).describe("when_above aborts the process instead of throwing"))
                   .param(ParamSpec::boolean("fail_on_start", false).describe("throw in the constructor")));
  registry.add(StageSpec::of<Stopper>("test.stopper", "Requests the end of the run at a tick")
                   .param(ParamSpec::integer("at_tick", 5).at_least(0).describe("tick")));
  registry.add(StageSpec::of<GoalSource>("test.goal_source", "Emits a Goal every tick")
                   .output<Goal>("goal", "a goal"));
  registry.add(StageSpec::of<HandleSource>("test.handle_source", "Emits an empty MapHandle every tick")
                   .output<MapHandle>("map", "a map handle"));
  registry.add(StageSpec::of<LatchedSum>("test.latched_sum", "out = trigger + held (held is latched)")
                   .input<TestNumber>("trigger", "fresh value")
                   .latched_input<TestNumber>("held", "sample-and-hold value")
                   .output<TestNumber>("out", "sum"));
  registry.add(StageSpec::of<Watch>("test.watch", "Reports a latched value every tick")
                   .latched_input<TestNumber>("in", "value")
                   .output<Metrics>("metrics", "{seen, work_ms}"));
  registry.add(StageSpec::of<Waiter>("test.waiter", "Latched input, drives the run until end_tick")
                   .latched_input<TestNumber>("in", "ignored", false)
                   .param(ParamSpec::integer("end_tick", 5))
                   .drives_the_run());
  registry.add(StageSpec::of<AllParams>("test.params", "One parameter of every type")
                   .optional_input<TestNumber>("in", "unused")
                   .param(ParamSpec::boolean("enabled", true).describe("a flag"))
                   .param(ParamSpec::integer("count", 3).range(0, 100).describe("an integer"))
                   .param(ParamSpec::real("voxel_size", 0.1).range(0.01, 1.0).in("m").describe("a length"))
                   .param(ParamSpec::string("mode", "fast").one_of({"fast", "merged", "simple"}).describe("a choice"))
                   .param(ParamSpec::path("data").make_optional().describe("an existing file"))
                   .param(ParamSpec::output_path("out", "out.bin").describe("a file to write"))
                   .param(ParamSpec::reals("origin", {0, 0, 0}).with_length(3).in("m").describe("a point"))
                   .param(ParamSpec::integers("sizes", {1, 2}).range(1, 10).describe("small integers"))
                   .param(ParamSpec::strings("tags", {}).one_of({"a", "b", "c"}).describe("labels"))
                   .param(ParamSpec::matrix("waypoints").with_length(3).make_optional().describe("points"))
                   .param(ParamSpec::required("name", ParamType::String).describe("a required name")));
}
