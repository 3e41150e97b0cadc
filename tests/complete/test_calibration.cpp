// The model card's calibration block: parsing with located errors, b_out = b * scale(b)
// (piecewise-linear in log b, constant outside), applied by complete.network unless
// calibration: none.
#include <catch2/catch.hpp>
#include <fstream>
#include <unistd.h>

#include "augplan/messages.hpp"
#include "augplan/complete/model_card.hpp"
#include "augplan/complete/network_completer.hpp"
#include "augplan/testing/stage_runner.hpp"
#include "onnx_writer.hpp"
#include "augplan_test_support.hpp"

using namespace augplan;
using namespace augplan::complete;
using augplan::testing::StageRunner;
using augplan::testing::StageSetup;
namespace fs = std::filesystem;
namespace onnx = augplan::test::onnx;

namespace {

fs::path tmp_dir() {
  static const fs::path d = augplan::test::temp_dir("calibration");
  return d;
}

// 32x16 model on [sparse_depth, prior_nearest]: depth = prior, b = 0.05 m everywhere.
fs::path model() {
  static const fs::path p = [] {
    onnx::Model m;
    m.input_shape = {1, 2, 16, 32};
    onnx::add_pointwise(m, "depth", {0, 1}, 0.0f);
    onnx::add_pointwise(m, "b", {0, 0}, 0.05f);
    const fs::path f = tmp_dir() / "b005.onnx";
    m.write(f.string());
    return f;
  }();
  return p;
}

// A card for model() named `name`.yaml (each variant its own file: complete.network pools
// its sessions by parameters), with `calibration` appended at the top level.
fs::path card(const std::string& name, const std::string& calibration, const char* output = nullptr) {
  const fs::path p = tmp_dir() / (name + ".yaml");
  std::ofstream(p) << "format: augplan.depth_completion/1\nmodel: b005.onnx\nz_max: 10.0\ninput:\n  width: 32\n"
                      "  height: 16\n  channels: [{source: sparse_depth}, {source: prior_nearest}]\noutput:\n"
                   << (output ? output : "  depth: {name: depth}\n  laplace_scale: {name: b, min: 0.001}\n")
                   << calibration;
  return p;
}

// "KEY: problem", the CardError's what() without the card prefix (checked to start with its
// key()), or "no error".
std::string card_error(const std::string& calibration, const char* output = nullptr) {
  const fs::path p = card("bad", calibration, output);
  try {
    load_model_card(p);
  } catch (const CardError& e) {
    const std::string prefix = "card '" + p.string() + "': ";
    const std::string what = e.what();
    CHECK(what.rfind(prefix, 0) == 0);
    const std::string rest = what.substr(prefix.size());
    CHECK(rest.rfind(e.key() + ": ", 0) == 0);
    return rest;
  }
  return "no error";
}

Image<float> sparse_frame() {
  Image<float> d(32, 16, 1, 0.0f);
  d.at(3, 4) = 1.5f;
  d.at(20, 10) = 3.0f;
  return d;
}

}  // namespace

TEST_CASE("calibration: a valid block is read, scale(b) is piecewise-linear in log b and constant outside", "[complete][calibration]") {
  const ModelCard c = load_model_card(card("valid", "calibration:\n  fitted_on: \"tum 150-189\"\n"
                                                    "  b: [0.1, 0.4, 1.6]\n  scale: [1.0, 2.0, 4.0]\n"));
  REQUIRE(c.calibration);
  CHECK(c.calibration->fitted_on == "tum 150-189");
  CHECK(c.calibration->b == std::vector<double>{0.1, 0.4, 1.6});
  CHECK(c.calibration->scale == std::vector<double>{1.0, 2.0, 4.0});
  const ScaleCalibration& k = *c.calibration;
  CHECK(k.factor(0.01) == 1.0);   // below the first centre
  CHECK(k.factor(0.1) == 1.0);
  CHECK(k.factor(0.2) == Approx(1.5));  // geometric midpoint of 0.1 and 0.4
  CHECK(k.factor(0.4) == Approx(2.0));
  CHECK(k.factor(0.8) == Approx(3.0));
  CHECK(k.factor(0.1 * std::pow(4.0, 0.25)) == Approx(1.25));
  CHECK(k.factor(1.6) == 4.0);
  CHECK(k.factor(50.0) == 4.0);   // above the last
  CHECK_FALSE(load_model_card(card("none", "")).calibration);
  const ScaleCalibration one{"", {0.3}, {2.0}};
  CHECK(one.factor(0.01) == 2.0);
  CHECK(one.factor(3.0) == 2.0);
}

TEST_CASE("calibration: each malformed block is refused naming its key", "[complete][calibration]") {
  CHECK(card_error("calibration: [1, 2]\n") ==
        "calibration: expected a mapping {fitted_on: ..., b: [...], scale: [...]}");
  CHECK(card_error("calibration: {fitted_on: x, b: [0.1], scale: [1], offset: 2}\n") ==
        "calibration.offset: unknown key (expected one of fitted_on, b, scale)");
  CHECK(card_error("calibration: {b: [0.1], scale: [1]}\n") == "calibration.fitted_on: missing (expected a string)");
  CHECK(card_error("calibration: {fitted_on: x, scale: [1]}\n") ==
        "calibration.b: missing (expected a non-empty list of numbers)");
  CHECK(card_error("calibration: {fitted_on: x, b: [], scale: []}\n").rfind("calibration.b: ", 0) == 0);
  CHECK(card_error("calibration: {fitted_on: x, b: 0.1, scale: [1]}\n").rfind("calibration.b: ", 0) == 0);
  CHECK(card_error("calibration: {fitted_on: x, b: [0.1, big], scale: [1, 1]}\n") ==
        "calibration.b[1]: expected a number, got 'big'");
  CHECK(card_error("calibration: {fitted_on: x, b: [0, 0.1], scale: [1, 1]}\n") ==
        "calibration.b[0]: must be > 0 (m), got 0");
  CHECK(card_error("calibration: {fitted_on: x, b: [0.1, 0.2, 0.2], scale: [1, 1, 1]}\n") ==
        "calibration.b[2]: must be greater than b[1] = 0.2 (strictly increasing), got 0.2");
  CHECK(card_error("calibration: {fitted_on: x, b: [0.1, 0.2], scale: [1, -1]}\n") ==
        "calibration.scale[1]: must be > 0, got -1");
  CHECK(card_error("calibration: {fitted_on: x, b: [0.1, .nan], scale: [1, 1]}\n") ==
        "calibration.b[1]: expected a finite number");
  CHECK(card_error("calibration: {fitted_on: x, b: [0.1, 0.2], scale: [1, 1, 1]}\n") ==
        "calibration.scale: has 3 entries, calibration.b has 2; expected one factor per centre");
  CHECK(card_error("calibration: {fitted_on: x, b: [0.1], scale: [1]}\n", "  depth: {name: depth}\n") ==
        "calibration: the card has no output.laplace_scale to calibrate");
}

TEST_CASE("calibration: the network's b is multiplied by scale(b), raw without calibration", "[complete][calibration]") {
  model();  // written on first use
  auto run_b = [](const fs::path& c, bool calibrate) {
    NetworkCompleter net(load_model_card(c));
    augplan::complete::RunOptions opt;
    opt.calibrate = calibrate;
    const NetworkOutput out = net.run(nullptr, sparse_frame(), opt);  // no colour channel: none needed
    REQUIRE(out.scale);
    float lo = 1e9f, hi = 0;
    for (float v : out.scale->storage()) lo = std::min(lo, v), hi = std::max(hi, v);
    CHECK(lo == hi);  // b is constant, so is its calibration
    return hi;
  };
  const fs::path twice = card("twice", "calibration: {fitted_on: x, b: [0.01, 1.0], scale: [2, 2]}\n");
  CHECK(run_b(twice, true) == Approx(0.1f).epsilon(1e-6));
  CHECK(run_b(twice, false) == Approx(0.05f).epsilon(1e-6));
  // 0.05 is the geometric midpoint of 0.025 and 0.1: factor (1 + 3) / 2.
  const fs::path mid = card("mid", "calibration: {fitted_on: x, b: [0.025, 0.1], scale: [1, 3]}\n");
  CHECK(run_b(mid, true) == Approx(0.1f).epsilon(1e-5));
}

TEST_CASE("calibration: complete.network applies the card's block unless calibration: none", "[complete][calibration][harness]") {
  const fs::path c = card("stage", "calibration: {fitted_on: x, b: [0.05], scale: [2.5]}\n");
  auto stage_b = [&](const char* mode) {
    StageRunner runner(StageSetup("complete.network")
                           .param("model", model().string())
                           .param("card", c.string())
                           .param("calibration", std::string(mode))
                           .param("report_ms", false)
                           .unconnected("rgb"));  // the card has no colour channel
    auto d = std::make_shared<DepthImage>();
    d->frame_id = "kinect_depth";
    d->depth = sparse_frame();
    runner.feed("depth", d);
    runner.tick();
    const auto out = runner.output<DepthImage>("depth");
    REQUIRE(out);
    REQUIRE(out->confidence);
    CHECK(out->confidence_kind == "laplace_scale");
    CHECK(out->frame_id == "kinect_depth");  // the input's frame, not a default
    CHECK(*runner.metric("colour_used") == 0);
    return out->confidence->at(7, 7);
  };
  CHECK(stage_b("card") == Approx(0.125f).epsilon(1e-6));
  CHECK(stage_b("none") == Approx(0.05f).epsilon(1e-6));
}
