// complete.network's colour modes: ignore feeds the colour channels at their card mean (so the
// colour image does not matter and may be left out), use always reads it, auto follows the
// frame ids (registered colour = the depth's frame_id); models without input.colour_free are
// refused for ignore and get unregistered colour in auto.
#include <catch2/catch.hpp>
#include <fcntl.h>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "augplan/messages.hpp"
#include "augplan/complete/model_card.hpp"
#include "augplan/testing/stage_runner.hpp"
#include "onnx_writer.hpp"
#include "augplan_test_support.hpp"

using namespace augplan;
using augplan::testing::StageRunner;
using augplan::testing::StageSetup;
namespace fs = std::filesystem;
namespace onnx = augplan::test::onnx;

namespace {

fs::path tmp_dir() {
  static const fs::path d = augplan::test::temp_dir("colour_free");
  return d;
}

// 32x32 model on [red, green, blue (ImageNet), sparse, mask, prior]:
// depth = prior + 0.1 m * (red' + green' + blue'), the primes being the normalised channels.
const fs::path& model() {
  static const fs::path p = [] {
    onnx::Model m;
    m.input_shape = {1, 6, 32, 32};
    onnx::add_pointwise(m, "depth", {0.01f, 0.01f, 0.01f, 0, 0, 1}, 0.0f);
    const fs::path f = tmp_dir() / "colour.onnx";
    m.write(f.string());
    return f;
  }();
  return p;
}

// The model's card, colour_free or not (two files: sessions are pooled by parameters).
fs::path card(bool colour_free) {
  const fs::path p = tmp_dir() / (colour_free ? "free.yaml" : "bound.yaml");
  std::ofstream(p) << "format: augplan.depth_completion/1\nmodel: colour.onnx\nz_max: 10.0\ninput:\n  width: 32\n"
                      "  height: 32\n  colour_free: "
                   << (colour_free ? "true" : "false")
                   << "\n  channels:\n"
                      "    - {source: red, mean: 0.485, std: 0.229}\n"
                      "    - {source: green, mean: 0.456, std: 0.224}\n"
                      "    - {source: blue, mean: 0.406, std: 0.225}\n"
                      "    - {source: sparse_depth}\n    - {source: valid_mask}\n    - {source: prior_nearest}\n"
                      "output:\n  depth: {name: depth}\n";
  return p;
}

StageSetup network(bool colour_free, const char* colour) {
  return StageSetup("complete.network")
      .param("model", model().string())
      .param("card", card(colour_free).string())
      .param("colour", std::string(colour))
      .param("report_ms", false);
}

std::shared_ptr<DepthImage> sparse() {
  auto d = std::make_shared<DepthImage>();  // frame_id "camera"
  d->depth = Image<float>(32, 32, 1, 0.0f);
  d->depth.at(5, 5) = 2.0f;
  d->depth.at(25, 20) = 4.0f;
  return d;
}

std::shared_ptr<RgbImage> rgb(std::uint8_t value, const std::string& frame = "camera") {
  auto c = std::make_shared<RgbImage>();
  c->frame_id = frame;
  c->image = Image<std::uint8_t>(32, 32, 3, value);
  return c;
}

// What the process writes to stderr (the stage loggers' sink) while it lives, until text().
class StderrCapture {
 public:
  StderrCapture() : file_(tmp_dir() / "stderr.txt") {
    std::fflush(stderr);
    saved_ = ::dup(2);
    const int fd = ::open(file_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 2);
    ::close(fd);
  }
  ~StderrCapture() { restore(); }
  std::string text() {
    restore();
    std::ifstream in(file_);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

 private:
  void restore() {
    if (saved_ < 0) return;
    std::fflush(stderr);
    ::dup2(saved_, 2);
    ::close(saved_);
    saved_ = -1;
  }
  fs::path file_;
  int saved_ = -1;
};

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

struct Result {
  std::vector<float> depth;
  double colour_used;
};

// One frame through `runner` (rgb left out when null).
Result run(StageRunner& runner, std::shared_ptr<RgbImage> colour) {
  if (colour) runner.feed("rgb", colour);
  runner.feed("depth", sparse());
  runner.tick();
  const auto out = runner.output<DepthImage>("depth");
  REQUIRE(out);
  return {out->depth.storage(), *runner.metric("colour_used")};
}

}  // namespace

TEST_CASE("colour: ignore gives the same depth whatever the colour image, also without one", "[complete][colour]") {
  StageRunner runner(network(true, "ignore"));
  const Result dark = run(runner, rgb(20)), bright = run(runner, rgb(230, "colour_camera"));
  CHECK(dark.depth == bright.depth);
  CHECK(dark.colour_used == 0);
  CHECK(bright.colour_used == 0);
  // The colour channels at their mean (0 after normalisation): depth = the nearest fill.
  CHECK(dark.depth[0] == Approx(2.0f).epsilon(1e-6));
  StageRunner without(network(true, "ignore").unconnected("rgb"));
  CHECK(run(without, nullptr).depth == dark.depth);
  // A colour image at the channel means (ImageNet, in 8 bits: 123.7, 116.3, 103.5) is close to it.
  StageRunner use(network(true, "use"));
  auto mean = rgb(0);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) mean->image.at(x, y, 0) = 104, mean->image.at(x, y, 1) = 116, mean->image.at(x, y, 2) = 124;
  const Result near_mean = run(use, mean);
  for (std::size_t i = 0; i < dark.depth.size(); ++i) REQUIRE(near_mean.depth[i] == Approx(dark.depth[i]).margin(0.01));
}

TEST_CASE("colour: use reads the colour even when it is not registered", "[complete][colour]") {
  StageRunner runner(network(false, "use"));
  const Result dark = run(runner, rgb(20, "colour_camera")), bright = run(runner, rgb(230));
  CHECK(dark.depth != bright.depth);
  CHECK(dark.colour_used == 1);
  CHECK(bright.colour_used == 1);
}

TEST_CASE("colour: auto uses registered colour and ignores unregistered colour with a colour_free card", "[complete][colour]") {
  StageRunner with_colour(network(true, "use")), without(network(true, "ignore"));
  const Result used = run(with_colour, rgb(230)), ignored = run(without, rgb(230));
  StageRunner runner(network(true, "auto"));
  const Result registered = run(runner, rgb(230, "camera"));
  CHECK(registered.colour_used == 1);
  CHECK(registered.depth == used.depth);
  const Result unregistered = run(runner, rgb(230, "colour_camera"));
  CHECK(unregistered.colour_used == 0);
  CHECK(unregistered.depth == ignored.depth);
  // rgb left out: the colour-free card runs without it.
  StageRunner alone(network(true, "auto").unconnected("rgb"));
  CHECK(run(alone, nullptr).colour_used == 0);
}

TEST_CASE("colour: a card without colour_free takes unregistered colour in auto and refuses ignore", "[complete][colour]") {
  StageRunner runner(network(false, "auto"));
  StderrCapture log;
  const Result a = run(runner, rgb(230, "colour_camera")), b = run(runner, rgb(20, "colour_camera"));
  const std::string warnings = log.text();
  // One warning for the run, naming the reason.
  CHECK(count(warnings, "the colour image (frame 'colour_camera') is not registered to the depth (frame 'camera'), "
                        "but the card '" + card(false).string() + "' is not colour_free") == 1);
  CHECK(a.colour_used == 1);
  CHECK(b.colour_used == 1);
  CHECK(a.depth != b.depth);
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH(StageRunner(network(false, "ignore")),
                    Contains("params.colour") && Contains("'ignore' feeds the colour channels at their mean") &&
                        Contains("does not say input.colour_free: true"));
  CHECK_THROWS_WITH(StageRunner(network(false, "auto").unconnected("rgb")),
                    Contains("params.colour") && Contains("the rgb input is not connected"));
  CHECK_THROWS_WITH(StageRunner(network(true, "use").unconnected("rgb")),
                    Contains("params.colour") && Contains("'use' needs the rgb input connected"));
}

TEST_CASE("colour: input.colour_free must be true or false", "[complete][colour]") {
  const fs::path p = tmp_dir() / "maybe.yaml";
  std::ofstream(p) << "format: augplan.depth_completion/1\nz_max: 10.0\ninput:\n  width: 32\n  height: 32\n"
                      "  colour_free: maybe\n  channels: [{source: red}]\noutput:\n  depth: {}\n";
  try {
    augplan::complete::load_model_card(p);
    FAIL("expected a CardError");
  } catch (const augplan::complete::CardError& e) {
    CHECK(e.key() == "input.colour_free");
    CHECK(std::string(e.what()) == "card '" + p.string() + "': input.colour_free: expected true or false, got 'maybe'");
  }
  CHECK_FALSE(augplan::complete::load_model_card(card(false)).colour_free);
  CHECK(augplan::complete::load_model_card(card(true)).colour_free);
}
