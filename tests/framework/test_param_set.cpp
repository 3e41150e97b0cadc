// SDK 2: parameters bound to struct members (augplan/param_set.hpp) and typed port handles
// (augplan/ports.hpp), alone and through the runtime.
#include <catch2/catch.hpp>

#include "augplan/param_set.hpp"
#include "augplan/ports.hpp"
#include "augplan_test_support.hpp"

using namespace augplan;

namespace {

enum class Mode { Fast, Exact };

struct DemoParams {
  double gain = 0.25;
  int kernel = 3;
  std::size_t samples = 200;
  bool enabled = true;
  Mode mode = Mode::Exact;
  std::string label = "demo";
  std::string model;  // a required path
  std::optional<Eigen::Vector3d> goal;
  std::vector<int> sizes = {1, 2};
  void validate() const {
    if (kernel % 2 == 0) throw ParamError("kernel", "must be odd, got " + std::to_string(kernel));
  }
};

const ParamSet<DemoParams>& demo_params() {
  static const ParamSet<DemoParams> set = ParamSet<DemoParams>()
      .bind("gain", &DemoParams::gain).range(0, 1).describe("fraction kept")
      .bind("kernel", &DemoParams::kernel).range(1, 31).in("px")
      .bind("samples", &DemoParams::samples)
      .bind("enabled", &DemoParams::enabled)
      .bind_choice("mode", &DemoParams::mode, {{"fast", Mode::Fast}, {"exact", Mode::Exact}})
      .bind("label", &DemoParams::label)
      .bind("model", &DemoParams::model).as_path().describe("model file")
      .bind("goal", &DemoParams::goal).in("m")
      .bind("sizes", &DemoParams::sizes);
  return set;
}

const ParamSpec& spec_named(const std::vector<ParamSpec>& specs, const std::string& name) {
  for (const ParamSpec& s : specs)
    if (s.name == name) return s;
  FAIL("no parameter " << name);
  throw std::logic_error("unreachable");
}

// A stage written only against the SDK 2 API: typed ports and a bound option struct.
constexpr Input<Metrics> kIn{"in"};
constexpr Output<Metrics> kOut{"out"};

class Gain final : public Stage {
 public:
  explicit Gain(StageContext& ctx) : p_(demo_params().read(ctx.params())) {}
  void process(Io& io) override {
    auto in = kIn(io);
    if (!in) return;
    auto m = io.make<Metrics>();
    m->set("scaled", in->value("value").value_or(0) * p_.gain)
        .set("kernel", p_.kernel)
        .set("samples", static_cast<double>(p_.samples))
        .set("fast", p_.mode == Mode::Fast)
        .set("goal_z", p_.goal ? p_.goal->z() : -1.0)
        .set("fresh", kIn.fresh(io));
    kOut.emit(io, m);  // a shared_ptr<Metrics>: the port's type is deduced
  }

 private:
  DemoParams p_;
};

const PluginRegistry& registry_with_gain() {
  static PluginRegistry* r = [] {
    auto* reg = new PluginRegistry();
    reg->load_search_path({AUGPLAN_BINARY_DIR "/test_plugins/good", AUGPLAN_BINARY_DIR "/lib/augplan/plugins"});
    StageSpec s = StageSpec::of<Gain>("demo.gain", "scales the input's 'value' by gain");
    s.inputs.push_back(kIn.declare("metrics with a 'value'"));
    s.outputs.push_back(kOut.declare("scaled, kernel, samples, fast, goal_z, fresh"));
    add_params(s, demo_params());
    s.checked_by([](const Params& p, PortTypes&) { demo_params().read(p); });
    reg->add_builtin("demo", {s});
    return reg;
  }();
  return *r;
}

RunResult run_text(const std::string& yaml) {
  const auto file = test::write_file(test::temp_dir("param_set") / "p.yaml", yaml);
  test::write_file(file.parent_path() / "m.onnx", "not read by the demo stage");
  BuildOptions opts;
  opts.output_dir = test::temp_dir("param_set_out");
  return run_graph(build_graph(load_pipeline(file), file, registry_with_gain(), opts));
}

std::string build_error(const std::string& yaml) {
  try {
    run_text(yaml);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "built";
}

}  // namespace

TEST_CASE("a ParamSet declares each member once: type, default from the initialiser, modifiers", "[param_set]") {
  const auto specs = demo_params().specs();
  REQUIRE(specs.size() == 9);
  CHECK(specs[0].name == "gain");  // binding order
  const ParamSpec& gain = spec_named(specs, "gain");
  CHECK(gain.type == ParamType::Double);
  CHECK(std::get<double>(*gain.default_value) == 0.25);
  CHECK(*gain.min == 0.0);
  CHECK(*gain.max == 1.0);
  CHECK(gain.doc == "fraction kept");
  const ParamSpec& kernel = spec_named(specs, "kernel");
  CHECK(kernel.type == ParamType::Int);
  CHECK(std::get<std::int64_t>(*kernel.default_value) == 3);
  CHECK(kernel.unit == "px");
  CHECK(*spec_named(specs, "samples").min == 0.0);  // unsigned members cannot go negative
  CHECK(spec_named(specs, "enabled").type == ParamType::Bool);
  const ParamSpec& mode = spec_named(specs, "mode");
  CHECK(mode.type == ParamType::String);
  CHECK(mode.choices == std::vector<std::string>{"fast", "exact"});
  CHECK(std::get<std::string>(*mode.default_value) == "exact");
  const ParamSpec& model = spec_named(specs, "model");
  CHECK(model.type == ParamType::Path);
  CHECK(model.is_required());  // an empty path default means the user must give it
  const ParamSpec& goal = spec_named(specs, "goal");
  CHECK(goal.type == ParamType::DoubleList);
  CHECK(goal.optional);
  CHECK(!goal.default_value);
  CHECK(*goal.length == 3);
  CHECK(spec_named(specs, "sizes").type == ParamType::IntList);
}

TEST_CASE("read() fills the struct from validated Params and runs validate()", "[param_set]") {
  std::map<std::string, ParamValue, std::less<>> v = {
      {"gain", 0.5}, {"kernel", std::int64_t{5}}, {"samples", std::int64_t{7}}, {"enabled", false},
      {"mode", std::string("fast")}, {"label", std::string("x")}, {"model", std::string("/m.onnx")},
      {"sizes", std::vector<std::int64_t>{4, 5, 6}}};
  DemoParams p = demo_params().read(Params(v));
  CHECK(p.gain == 0.5);
  CHECK(p.kernel == 5);
  CHECK(p.samples == 7u);
  CHECK(!p.enabled);
  CHECK(p.mode == Mode::Fast);
  CHECK(p.label == "x");
  CHECK(p.model == "/m.onnx");
  CHECK(!p.goal);
  CHECK(p.sizes == std::vector<int>{4, 5, 6});
  v["goal"] = std::vector<double>{1, 2, 3};
  CHECK(demo_params().read(Params(v)).goal->z() == 3.0);
  v["kernel"] = std::int64_t{4};
  CHECK_THROWS_WITH(demo_params().read(Params(v)), "must be odd, got 4");
  v["kernel"] = std::int64_t{1} << 40;
  CHECK_THROWS_WITH(demo_params().read(Params(v)),
                    "value 1099511627776 does not fit this parameter's integer type");
}

TEST_CASE("include() binds a shared group to a nested member, with the outer struct's defaults", "[param_set]") {
  struct MountParams {
    double height = 0.1;
    std::string frame = "camera";
    void validate() const {
      if (height > 1) throw ParamError("height", "must be <= 1 m");
    }
  };
  struct CameraParams {
    int width = 320;
    MountParams mount{0.25, "optical"};  // this stage's own defaults for the shared group
  };
  static const ParamSet<MountParams> mount = ParamSet<MountParams>()
      .bind("height", &MountParams::height).in("m").bind("frame", &MountParams::frame);
  const ParamSet<CameraParams> camera =
      ParamSet<CameraParams>().bind("width", &CameraParams::width).include(&CameraParams::mount, mount);
  const auto specs = camera.specs();
  REQUIRE(specs.size() == 3);
  CHECK(std::get<double>(*spec_named(specs, "height").default_value) == 0.25);
  CHECK(spec_named(specs, "height").unit == "m");
  CHECK(std::get<std::string>(*spec_named(specs, "frame").default_value) == "optical");
  std::map<std::string, ParamValue, std::less<>> v = {{"width", std::int64_t{64}}, {"height", 0.5},
                                                      {"frame", std::string("x")}};
  const CameraParams p = camera.read(Params(v));
  CHECK(p.width == 64);
  CHECK(p.mount.height == 0.5);
  CHECK(p.mount.frame == "x");
  v["height"] = 2.0;
  CHECK_THROWS_WITH(camera.read(Params(v)), "must be <= 1 m");
}

TEST_CASE("a path of members binds a library's option struct held whole, and scaled() converts units", "[param_set]") {
  // A library's options in its own units (radians), nested two levels deep, and a stage that
  // holds them whole with its own defaults - no copy of the fields, no conversion function.
  struct LimitsOptions {
    double v_max = 1.0;
    Mode mode = Mode::Fast;
  };
  struct PlannerOptions {
    double fov = 1.0;  // rad
    LimitsOptions limits;
  };
  struct StageParams {
    PlannerOptions planner{60.0 * 3.14159265358979323846 / 180.0, {2.5, Mode::Exact}};
  };
  constexpr double kPi = 3.14159265358979323846;
  const ParamSet<StageParams> set = ParamSet<StageParams>()
      .bind("fov_deg", &StageParams::planner, &PlannerOptions::fov).scaled(kPi, 180).range(1, 179).in("deg")
      .bind("v_max", &StageParams::planner, &PlannerOptions::limits, &LimitsOptions::v_max).at_least(0.1)
      .bind_choice("mode", {{"fast", Mode::Fast}, {"exact", Mode::Exact}}, &StageParams::planner,
                   &PlannerOptions::limits, &LimitsOptions::mode);
  const auto specs = set.specs();
  REQUIRE(specs.size() == 3);
  // Defaults in the parameter's units, from the stage's initialiser of the nested struct.
  CHECK(std::get<double>(*spec_named(specs, "fov_deg").default_value) == 60.0);
  CHECK(*spec_named(specs, "fov_deg").max == 179.0);
  CHECK(std::get<double>(*spec_named(specs, "v_max").default_value) == 2.5);
  CHECK(std::get<std::string>(*spec_named(specs, "mode").default_value) == "exact");
  std::map<std::string, ParamValue, std::less<>> v = {{"fov_deg", 90.0}, {"v_max", 4.0}, {"mode", std::string("fast")}};
  const StageParams p = set.read(Params(v));
  CHECK(p.planner.fov == 90.0 * kPi / 180);  // bit for bit: multiplied, then divided
  CHECK(p.planner.limits.v_max == 4.0);
  CHECK(p.planner.limits.mode == Mode::Fast);
  // Absent parameters keep the initialiser's bits (no round trip through degrees).
  const StageParams q = set.read(Params(std::map<std::string, ParamValue, std::less<>>{}));
  CHECK(q.planner.fov == 60.0 * kPi / 180.0);
  CHECK(q.planner.limits.v_max == 2.5);
  CHECK_THROWS_WITH(ParamSet<StageParams>().bind_choice("mode", {{"fast", Mode::Fast}}, &StageParams::planner,
                                                        &PlannerOptions::limits, &LimitsOptions::mode),
                    "ParamSet: the default of 'mode' has no name in its table");
}

TEST_CASE("add_params() checks the struct at graph build, before a stage's own checks", "[param_set]") {
  StageSpec spec = StageSpec::of<Gain>("demo.checked", "demo");
  add_params(spec, demo_params());
  std::vector<std::string> order;
  spec.checked_by([&order](const Params&, PortTypes&) { order.push_back("own"); });
  std::map<std::string, ParamValue, std::less<>> v = {{"kernel", std::int64_t{4}}, {"model", std::string("/m.onnx")}};
  PortTypes types;
  CHECK_THROWS_WITH(spec.check(Params(v), types), "must be odd, got 4");  // validate(), at its key
  CHECK(order.empty());
  v["kernel"] = std::int64_t{5};
  spec.check(Params(v), types);
  CHECK(order == std::vector<std::string>{"own"});
}

TEST_CASE("a misuse of the builder is a programming error", "[param_set]") {
  struct P {
    int a = 0;
    Mode m = Mode::Fast;
  };
  CHECK_THROWS_WITH(ParamSet<P>().range(0, 1), "ParamSet: a modifier before the first bind()");
  CHECK_THROWS_WITH(ParamSet<P>().bind("a", &P::a).as_path(), "ParamSet: 'a' is not a string member");
  CHECK_THROWS_WITH(ParamSet<P>().bind_choice("m", &P::m, {{"exact", Mode::Exact}}),
                    "ParamSet: the default of 'm' has no name in its table");
  CHECK_THROWS_WITH(ParamSet<P>().bind("a", &P::a).scaled(2.0),
                    "ParamSet: scaled() needs a double member and non-zero factors ('a')");
}

TEST_CASE("a stage on typed ports and a bound struct runs in a graph", "[param_set]") {
  const RunResult r = run_text(R"(
stages:
  src: {type: test.counter, params: {start: 2, step: 2, count: 3}}
  to: {type: test.to_metrics, inputs: {in: src.value}}
  gain:
    type: demo.gain
    inputs: {in: to.metrics}
    params: {gain: 0.5, kernel: 7, samples: 11, mode: fast, model: m.onnx, goal: [1, 2, 3.5]}
)");
  REQUIRE(r.ok);
  std::vector<double> scaled;
  for (const auto& rec : r.records)
    if (rec.stage == "gain") {
      scaled.push_back(*rec.metrics->value("scaled"));
      CHECK(*rec.metrics->value("kernel") == 7);
      CHECK(*rec.metrics->value("samples") == 11);
      CHECK(*rec.metrics->value("fast") == 1);
      CHECK(*rec.metrics->value("goal_z") == 3.5);
      CHECK(*rec.metrics->value("fresh") == 1);
    }
  CHECK(scaled == std::vector<double>{1, 2, 3});
}

TEST_CASE("bound parameters get the runtime's located errors", "[param_set]") {
  const std::string base = R"(
stages:
  src: {type: test.counter, params: {count: 1}}
  to: {type: test.to_metrics, inputs: {in: src.value}}
  gain:
    type: demo.gain
    inputs: {in: to.metrics}
)";
  // Range from the binding, checked before the stage exists; cross-field rule from validate().
  CHECK_THAT(build_error(base + "    params: {gain: 2, model: m.onnx}\n"),
             Catch::Contains("p.yaml:8:") && Catch::Contains("gain") && Catch::Contains("2"));
  CHECK_THAT(build_error(base + "    params: {kernel: 4, model: m.onnx}\n"),
             Catch::Contains("p.yaml:8:") && Catch::Contains("kernel") && Catch::Contains("must be odd, got 4"));
  CHECK_THAT(build_error(base + "    params: {mode: slow, model: m.onnx}\n"),
             Catch::Contains("mode") && Catch::Contains("fast") && Catch::Contains("exact"));
  CHECK_THAT(build_error(base + "    params: {}\n"), Catch::Contains("model"));
  CHECK_THAT(build_error(base + "    params: {model: m.onnx, goal: [1, 2]}\n"), Catch::Contains("goal"));
}
