// complete.network with tiny ONNX models written by tests/complete/onnx_writer.hpp: expected
// numbers for absolute / residual / colour-normalised outputs and the Laplace scale, resizing,
// and the documented errors for bad model files and card mismatches.
#include <catch2/catch.hpp>
#include <fstream>
#include <unistd.h>

#include "augplan/params.hpp"
#include "augplan/complete/complete_stages.hpp"
#include "depth_test_data.hpp"
#include "augplan/complete/model_card.hpp"
#include "augplan/complete/nearest_fill.hpp"
#include "augplan/complete/network_completer.hpp"
#include "onnx_writer.hpp"
#include "augplan_test_support.hpp"

using namespace augplan;
using namespace augplan::complete;
namespace fs = std::filesystem;
namespace onnx = augplan::test::onnx;

namespace {

fs::path tmp_dir() {
  static const fs::path d = augplan::test::temp_dir("network");
  return d;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

// Channels: red, green, blue (ImageNet-normalised), sparse/z_max, mask, prior/z_max.
const char* kChannels = R"(
  channels:
    - {source: red, mean: 0.485, std: 0.229}
    - {source: green, mean: 0.456, std: 0.224}
    - {source: blue, mean: 0.406, std: 0.225}
    - {source: sparse_depth}
    - {source: valid_mask}
    - {source: prior_nearest}
)";

std::string card_text(int w, int h, const std::string& output, const std::string& extra_input = "",
                      const char* channels = kChannels) {
  return "format: augplan.depth_completion/1\nz_max: 10.0\ninput:\n  width: " + std::to_string(w) +
         "\n  height: " + std::to_string(h) + "\n" + extra_input + channels + "output:\n" + output;
}

// Model: depth = prior channel (so depth = nearest fill), b = 0.05 m everywhere.
fs::path prior_model(int w, int h, const std::string& name, bool with_scale, int depth_channels = 1) {
  onnx::Model m;
  m.input_shape = {1, 6, h, w};
  std::vector<float> wd(6 * depth_channels, 0.0f);
  for (int k = 0; k < depth_channels; ++k) wd[6 * k + 5] = 1.0f;
  onnx::add_pointwise(m, "depth", wd, 0.0f, depth_channels);
  if (with_scale) onnx::add_pointwise(m, "b", std::vector<float>(6, 0.0f), 0.05f);
  const fs::path p = tmp_dir() / (name + ".onnx");
  m.write(p.string());
  return p;
}

test::Frame small_frame(int w, int h) {
  test::Frame f{test::checker_noise(w, h, 4), Image<float>(w, h)};
  Rng rng(8);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (rng.bernoulli(0.05)) f.depth.at(x, y) = static_cast<float>(rng.uniform(0.5, 6.0));
  return f;
}

std::string model_error(const fs::path& model, const fs::path& card = {}) {
  try {
    ModelCard c = load_model_card(card.empty() ? default_card_path(model) : card, model);
    NetworkCompleter n(std::move(c));
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("network: a prior-copy model reproduces the nearest fill, Laplace scale -> confidence", "[complete][network]") {
  const fs::path model = prior_model(64, 48, "prior", true);
  write(default_card_path(model), card_text(64, 48, "  depth: {name: depth, mode: absolute}\n  laplace_scale: {name: b}\n"));
  NetworkCompleter net(load_model_card(default_card_path(model)));
  const test::Frame f = small_frame(64, 48);
  const Image<float> nn = nearest_fill(f.depth).depth;
  for (bool keep : {false, true}) {
    const NetworkOutput out = net.run(f.bgr, f.depth, keep);
    REQUIRE(out.scale);
    float worst = 0, worst_b = 0;
    for (std::size_t i = 0; i < nn.size(); ++i) {
      worst = std::max(worst, std::abs(out.depth.data()[i] - nn.data()[i]));
      worst_b = std::max(worst_b, std::abs(out.scale->data()[i] - 0.05f));
      if (keep && f.depth.data()[i] > 0) REQUIRE(out.depth.data()[i] == f.depth.data()[i]);
    }
    CHECK(worst < 1e-5f);  // (prior / 10) * 10 in float
    CHECK(worst_b < 1e-7f);
  }
}

TEST_CASE("network: lower_bound_scales moves predicted pixels k scales toward the camera", "[complete][network]") {
  const fs::path model = prior_model(64, 48, "prior_lb", true);  // depth = nearest fill, b = 0.05 m
  write(default_card_path(model), card_text(64, 48, "  depth: {name: depth, mode: absolute}\n  laplace_scale: {name: b}\n"));
  NetworkCompleter net(load_model_card(default_card_path(model)));
  test::Frame f = small_frame(64, 48);
  f.depth.at(3, 3) = 0.15f;  // its nearest-fill neighbours: 0.15 - 2 * 0.05 < 0.15 / 2 -> invalid
  const Image<float> nn = nearest_fill(f.depth).depth;
  complete::RunOptions opt;
  opt.lower_bound_scales = 2.0;
  const NetworkOutput out = net.run(&f.bgr, f.depth, opt);
  std::size_t shifted = 0, dropped = 0;
  for (std::size_t i = 0; i < nn.size(); ++i) {
    const float z = out.depth.data()[i];
    if (f.depth.data()[i] > 0) {
      REQUIRE(z == f.depth.data()[i]);  // measured: unchanged
    } else if (nn.data()[i] - 0.1f >= 0.5f * nn.data()[i]) {
      REQUIRE(z == Approx(nn.data()[i] - 0.1f).margin(1e-5));
      ++shifted;
    } else {
      REQUIRE(z == 0.0f);
      ++dropped;
    }
  }
  CHECK(shifted > 2000);
  CHECK(dropped > 0);
  // Off (0) is the plain output.
  opt.lower_bound_scales = 0.0;
  const NetworkOutput plain = net.run(&f.bgr, f.depth, opt);
  for (std::size_t i = 0; i < nn.size(); ++i) REQUIRE(plain.depth.data()[i] == Approx(nn.data()[i]).margin(1e-5));
}

TEST_CASE("network: measured_min_scale gives measured pixels the card's minimum scale", "[complete][network]") {
  const fs::path model = prior_model(64, 48, "prior_ms", true);  // depth = nearest fill, b = 0.05 m
  write(default_card_path(model),
        card_text(64, 48, "  depth: {name: depth, mode: absolute}\n  laplace_scale: {name: b, min: 0.005}\n"));
  NetworkCompleter net(load_model_card(default_card_path(model)));
  const test::Frame f = small_frame(64, 48);
  complete::RunOptions opt;
  opt.measured_min_scale = true;
  const NetworkOutput out = net.run(&f.bgr, f.depth, opt);
  opt.measured_min_scale = false;
  const NetworkOutput plain = net.run(&f.bgr, f.depth, opt);
  REQUIRE(out.scale);
  REQUIRE(plain.scale);
  std::size_t measured = 0;
  for (std::size_t i = 0; i < out.depth.size(); ++i) {
    REQUIRE(out.depth.data()[i] == plain.depth.data()[i]);  // depth untouched
    if (f.depth.data()[i] > 0) {
      REQUIRE(out.scale->data()[i] == 0.005f);
      ++measured;
    } else {
      REQUIRE(out.scale->data()[i] == plain.scale->data()[i]);
    }
  }
  CHECK(measured > 50);
  CHECK(plain.scale->data()[0] == Approx(0.05f));  // off: the network's b everywhere
}

TEST_CASE("network: near_surface_px grows near surfaces into far ones at depth edges", "[complete][network]") {
  const fs::path model = prior_model(64, 48, "prior_ns", true);  // depth = nearest fill
  write(default_card_path(model), card_text(64, 48, "  depth: {name: depth, mode: absolute}\n  laplace_scale: {name: b}\n"));
  NetworkCompleter net(load_model_card(default_card_path(model)));
  // A near wall (1 m, columns < 32) beside a far room (4 m), measured only at a few pixels.
  test::Frame f = small_frame(64, 48);
  f.depth = Image<float>(64, 48);
  for (int v = 0; v < 48; v += 8) {
    f.depth.at(4, v) = 1.0f;
    f.depth.at(29, v) = 1.0f;
    f.depth.at(36, v) = 4.0f;
    f.depth.at(60, v) = 4.0f;
  }
  complete::RunOptions opt;
  const NetworkOutput plain = net.run(&f.bgr, f.depth, opt);
  opt.near_surface_px = 3;
  const NetworkOutput grown = net.run(&f.bgr, f.depth, opt);
  // The nearest fill splits 29..36 between 32 and 33; grown, the near depth reaches 3 columns further.
  for (int v = 1; v < 47; ++v) {
    if (v % 8 == 0) continue;
    CAPTURE(v);
    REQUIRE(plain.depth.at(32, v) == 1.0f);
    REQUIRE(plain.depth.at(33, v) == 4.0f);
    for (int u = 33; u <= 35; ++u) REQUIRE(grown.depth.at(u, v) == 1.0f);
    REQUIRE(grown.depth.at(36, v) == 4.0f);
    REQUIRE(grown.depth.at(45, v) == 4.0f);  // far from the edge: unchanged
  }
  // Measured far pixels stay what was measured, even next to the near wall.
  for (int v = 0; v < 48; v += 8) REQUIRE(grown.depth.at(36, v) == 4.0f);
}

TEST_CASE("network: flip_average averages the model's output with its output on the mirrored frame", "[complete][network]") {
  // A model that is not mirror-symmetric: depth = the prior one column to the right (zero past
  // the border), b = a tenth of its normalised value. On a ramp rising 0.1 m per column the plain run is one
  // column ahead; the mirrored run, flipped back, is one column behind; their mean is the ramp.
  const auto shifted_model = [](int w, int h, const std::string& name) {
    onnx::Model m;
    m.input_shape = {1, 6, h, w};
    for (const auto& [out, gain] : {std::pair<std::string, float>{"depth", 1.0f}, {"b", 0.1f}}) {
      std::vector<float> k(6 * 3, 0.0f);
      k[5 * 3 + 2] = gain;  // channel prior_nearest, kernel column +1
      m.initializers.push_back({out + "_w", {1, 6, 1, 3}, k});
      m.initializers.push_back({out + "_b", {1}, {0.0f}});
      m.nodes.push_back({"Conv", {m.input, out + "_w", out + "_b"}, {out}, {{"kernel_shape", {1, 3}}, {"pads", {0, 1, 0, 1}}}});
      m.outputs.push_back({out, {1, 1, h, w}});
    }
    const fs::path p = tmp_dir() / (name + ".onnx");
    m.write(p.string());
    write(default_card_path(p),
          card_text(w, h, "  depth: {name: depth, mode: absolute}\n  laplace_scale: {name: b}\n", "  multiple_of: 8\n"));
    return p;
  };
  test::Frame f = small_frame(40, 24);
  for (int y = 0; y < 24; ++y)
    for (int x = 0; x < 40; ++x) f.depth.at(x, y) = 1.0f + 0.1f * x;
  complete::RunOptions opt;
  opt.keep_measured = false;
  SECTION("full size") {
    NetworkCompleter net(load_model_card(default_card_path(shifted_model(40, 24, "shifted"))));
    const NetworkOutput plain = net.run(&f.bgr, f.depth, opt);
    opt.flip_average = true;
    const NetworkOutput both = net.run(&f.bgr, f.depth, opt);
    REQUIRE(both.scale);
    for (int y = 0; y < 24; ++y) {
      for (int x = 1; x < 39; ++x) {
        CAPTURE(x, y);
        REQUIRE(plain.depth.at(x, y) == Approx(1.1 + 0.1 * x).margin(1e-5));
        REQUIRE(both.depth.at(x, y) == Approx(1.0 + 0.1 * x).margin(1e-5));
        REQUIRE(both.scale->at(x, y) == Approx(0.01 + 0.001 * x).margin(1e-6));  // b from prior / z_max
      }
      REQUIRE(both.depth.at(0, y) == Approx(0.55).margin(1e-5));  // (1.1 + the zero past the border) / 2
    }
  }
  SECTION("downscale 2: the mirrored rows are padded anew") {
    // 20x12 data cells padded to 24x16 (2 columns each side): each cell keeps its nearer
    // (left) column, 1 + 0.2 X; bilinear x2 gives 1 + 0.1 x - 0.05 away from the edge cells.
    NetworkCompleter net(load_model_card(default_card_path(shifted_model(40, 24, "shifted_ds"))));
    opt.downscale = 2;
    opt.flip_average = true;
    const NetworkOutput both = net.run(&f.bgr, f.depth, opt);
    for (int y = 0; y < 24; ++y) {
      for (int x = 3; x < 37; ++x) {
        CAPTURE(x, y);
        REQUIRE(both.depth.at(x, y) == Approx(0.95 + 0.1 * x).margin(1e-5));
      }
      // The first cell: its right neighbour (1.2 m) and, in the mirrored run, the padding past
      // the mirrored row's end, which repeats the first cell (1 m): 1.1 m. Padding left as it
      // was before the mirror would repeat the last cell (4.8 m): 3 m.
      REQUIRE(both.depth.at(0, y) == Approx(1.1).margin(1e-5));
      // The last cell: its own value (the padding repeats it, 4.8 m) and its left neighbour's.
      REQUIRE(both.depth.at(39, y) == Approx(4.7).margin(1e-5));
    }
  }
}

TEST_CASE("network: residual output adds to the prior, colour channels are normalised as the card says", "[complete][network]") {
  const test::Frame f = small_frame(32, 32);
  const Image<float> nn = nearest_fill(f.depth).depth;
  {
    onnx::Model m;
    m.input_shape = {1, 6, 32, 32};
    onnx::add_pointwise(m, "res", std::vector<float>(6, 0.0f), 0.01f);  // +0.01 * z_max = +0.1 m
    const fs::path p = tmp_dir() / "residual.onnx";
    m.write(p.string());
    write(default_card_path(p), card_text(32, 32, "  depth: {mode: residual}\n"));
    NetworkCompleter net(load_model_card(default_card_path(p)));
    const NetworkOutput out = net.run(f.bgr, f.depth, false);
    CHECK(!out.scale);
    for (std::size_t i = 0; i < nn.size(); ++i) REQUIRE(out.depth.data()[i] == Approx(nn.data()[i] + 0.1f).margin(1e-5));
  }
  {
    // depth / z_max = (red / 255 - 0.485) / 0.229  =>  depth = 10 * that (clamped at 1 mm).
    onnx::Model m;
    m.input_shape = {1, 6, 32, 32};
    onnx::add_pointwise(m, "d", {1, 0, 0, 0, 0, 0}, 0.0f);
    const fs::path p = tmp_dir() / "red.onnx";
    m.write(p.string());
    write(default_card_path(p), card_text(32, 32, "  depth: {}\n"));
    NetworkCompleter net(load_model_card(default_card_path(p)));
    const NetworkOutput out = net.run(f.bgr, f.depth, false);
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 32; ++x) {
        const double red = f.bgr.at(x, y, 2);
        const double expect = std::max(10.0 * (red / 255.0 - 0.485) / 0.229, 1e-3);
        REQUIRE(out.depth.at(x, y) == Approx(expect).margin(1e-4));
      }
  }
}

TEST_CASE("network: frames at another size are resized, or rejected when the card says so", "[complete][network]") {
  const fs::path model = prior_model(32, 32, "resize", false);
  write(default_card_path(model), card_text(32, 32, "  depth: {}\n"));
  NetworkCompleter net(load_model_card(default_card_path(model)));
  test::Frame f = small_frame(64, 64);
  const NetworkOutput out = net.run(f.bgr, f.depth, true);
  CHECK(out.depth.width() == 64);
  CHECK(out.depth.height() == 64);
  for (std::size_t i = 0; i < f.depth.size(); ++i) {
    REQUIRE(out.depth.data()[i] > 0.0f);
    if (f.depth.data()[i] > 0) REQUIRE(out.depth.data()[i] == f.depth.data()[i]);
  }
  write(default_card_path(model), card_text(32, 32, "  depth: {}\n", "  on_size_mismatch: reject\n"));
  NetworkCompleter strict(load_model_card(default_card_path(model)));
  CHECK_THROWS_WITH(strict.run(f.bgr, f.depth, true),
                    "complete.network: input is rgb 64x64, depth 64x64; the model takes 32x32 and resizing is off "
                    "(on_size_mismatch: reject)");
}

TEST_CASE("network: downscale runs the model at 1/f, keeps the nearest sample per cell, upsamples onto the full prior", "[complete][network]") {
  // 64x48 at downscale 2: the model sees 32x24 data rows padded to 32x32 (multiple_of 16).
  const fs::path model = prior_model(64, 48, "downscale", true);  // depth = prior channel, b = 0.05 m
  write(default_card_path(model), card_text(64, 48, "  depth: {name: depth, mode: absolute}\n  laplace_scale: {name: b}\n"));
  NetworkCompleter net(load_model_card(default_card_path(model)));
  test::Frame f = small_frame(64, 48);
  // Dense depth rising by 1 cm per row: each 2x2 cell keeps its upper row (the nearer sample),
  // 1 + 0.02 Y at model row Y; bilinear x2 (pixel centres) gives 1 + 0.01 y - 0.005 at row y.
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) f.depth.at(x, y) = 1.0f + 0.01f * y;
  complete::RunOptions opt;
  opt.keep_measured = false;
  opt.downscale = 2;
  const NetworkOutput out = net.run(&f.bgr, f.depth, opt);
  REQUIRE(out.depth.width() == 64);
  REQUIRE(out.depth.height() == 48);
  CHECK(out.model_pixels == 32 * 24);
  REQUIRE(out.scale);
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) {
      const double expect = y == 0 ? 1.0 : y == 47 ? 1.46 : 1.0 + 0.01 * y - 0.005;
      REQUIRE(out.depth.at(x, y) == Approx(expect).margin(1e-5));  // a crop off by a padding row: 2 cm
      REQUIRE(out.scale->at(x, y) == Approx(0.05).margin(1e-7));
    }
  // Residual mode: the upsampled residual lands on the full-resolution nearest fill, so depth
  // edges stay where they were measured.
  onnx::Model m;
  m.input_shape = {1, 6, 48, 64};
  onnx::add_pointwise(m, "res", std::vector<float>(6, 0.0f), 0.01f);  // +0.1 m
  const fs::path p = tmp_dir() / "downscale_residual.onnx";
  m.write(p.string());
  write(default_card_path(p), card_text(64, 48, "  depth: {mode: residual}\n"));
  NetworkCompleter res(load_model_card(default_card_path(p)));
  const test::Frame g = small_frame(64, 48);
  const Image<float> nn = nearest_fill(g.depth).depth;
  const NetworkOutput r = res.run(&g.bgr, g.depth, opt);
  for (std::size_t i = 0; i < nn.size(); ++i) REQUIRE(r.depth.data()[i] == Approx(nn.data()[i] + 0.1f).margin(1e-5));
  // Frames must be at the card's size; the factor must be >= 1.
  const test::Frame big = small_frame(128, 96);
  CHECK_THROWS_WITH(res.run(&big.bgr, big.depth, opt),
                    "complete.network: input is rgb 128x96, depth 128x96; the model takes 64x48, and downscale 2 "
                    "needs frames at the model's size");
  opt.downscale = -1;
  CHECK_THROWS_WITH(res.run(&g.bgr, g.depth, opt), "complete.network: downscale -1: expected >= 1 (0 = the card's)");
  // 0 (the stage's default) takes the card's input.downscale: 1 without one, else the card's factor.
  opt.downscale = 0;
  CHECK(net.run(&f.bgr, f.depth, opt).model_pixels == 64 * 48);
  write(default_card_path(model), card_text(64, 48, "  depth: {name: depth, mode: absolute}\n  laplace_scale: {name: b}\n",
                                            "  downscale: 2\n"));
  NetworkCompleter half(load_model_card(default_card_path(model)));
  const NetworkOutput by_card = half.run(&f.bgr, f.depth, opt);
  CHECK(by_card.model_pixels == 32 * 24);
  for (std::size_t i = 0; i < out.depth.size(); ++i) REQUIRE(by_card.depth.data()[i] == out.depth.data()[i]);
  write(default_card_path(model), card_text(64, 48, "  depth: {}\n", "  downscale: 5\n"));
  CHECK_THROWS_WITH(load_model_card(default_card_path(model)), Catch::Contains("input.downscale") && Catch::Contains("must be in [1, 4], got 5"));
}

TEST_CASE("network: bad model files and card mismatches give the documented errors", "[complete][network]") {
  const std::string dir = tmp_dir().string();
  // Corrupt model file.
  const fs::path corrupt = tmp_dir() / "corrupt.onnx";
  write(corrupt, "this is not a protobuf \x01\x02\x03 at all");
  write(default_card_path(corrupt), card_text(32, 32, "  depth: {}\n"));
  CHECK(model_error(corrupt) == "cannot load ONNX model '" + dir +
                                    "/corrupt.onnx' (not a valid ONNX file, or an operator OpenCV 4.6.0 does not "
                                    "support): Failed to parse ONNX model: " + dir + "/corrupt.onnx");
  // Missing model and missing card.
  CHECK(model_error(tmp_dir() / "absent.onnx", default_card_path(corrupt)) == "ONNX model '" + dir + "/absent.onnx' not found");
  CHECK(model_error(tmp_dir() / "nocard.onnx") ==
        "card '" + dir + "/nocard.yaml': file not found (every model needs a card next to it, see docs/depth-completion.md)");

  const fs::path one = prior_model(32, 32, "one_output", false);
  // The card declares a Laplace output the model does not have.
  write(default_card_path(one), card_text(32, 32, "  depth: {}\n  laplace_scale: {}\n"));
  CHECK(model_error(one) == "model '" + dir + "/one_output.onnx' has 1 output(s), the card '" + dir +
                                "/one_output.yaml' declares 2 (depth, laplace_scale)");
  // Named output that does not exist.
  write(default_card_path(one), card_text(32, 32, "  depth: {name: depth_m}\n"));
  CHECK(model_error(one) == "model '" + dir + "/one_output.onnx' has no output named 'depth_m' (card '" + dir +
                                "/one_output.yaml'); its outputs are 'depth'");
  // Channel count: the card lists 4 channels, the model's convolution wants 6.
  write(default_card_path(one),
        card_text(32, 32, "  depth: {}\n", "",
                  "  channels: [{source: red}, {source: green}, {source: blue}, {source: sparse_depth}]\n"));
  CHECK_THAT(model_error(one), Catch::Matchers::StartsWith("dry run of model '" + dir +
                                                           "/one_output.onnx' on a 1x4x32x32 input (from card '" + dir +
                                                           "/one_output.yaml') failed: "));
  // Output shape: a 2-channel depth output.
  const fs::path two = prior_model(32, 32, "two_channels", false, 2);
  write(default_card_path(two), card_text(32, 32, "  depth: {}\n"));
  CHECK(model_error(two) == "model '" + dir + "/two_channels.onnx': output 'depth' (depth) has shape [1, 2, 32, 32], "
                                "the card '" + dir + "/two_channels.yaml' expects [1, 1, 32, 32]");

  // Card errors.
  auto card_error = [&](const std::string& text) {
    write(default_card_path(one), text);
    return model_error(one);
  };
  const std::string c = "card '" + dir + "/one_output.yaml': ";
  CHECK(card_error(card_text(30, 32, "  depth: {}\n")) == c + "input.width: 30 is not a multiple of 16 (input.multiple_of)");
  CHECK(card_error(card_text(32, 32, "  depth: {}\n", "", "  channels: [{source: depth}]\n")) ==
        c + "input.channels[0].source: unknown source 'depth' (expected one of red, green, blue, grey, sparse_depth, "
            "valid_mask, prior_nearest)");
  CHECK(card_error(card_text(32, 32, "  depth: {mode: residual}\n", "", "  channels: [{source: red}]\n")) ==
        c + "output.depth.mode: 'residual' needs a prior_nearest input channel (the residual is added to it)");
  CHECK(card_error("format: other/2\n") == c + "format: unsupported format 'other/2' (expected 'augplan.depth_completion/1')");
  CHECK(card_error(card_text(32, 32, "  depth: {}\n", "  colour: bgr\n")) ==
        c + "input.colour: unknown key (expected one of name, width, height, multiple_of, downscale, on_size_mismatch, "
            "colour_free, channels)");
}

TEST_CASE("network: the stage's check hook reports model errors as ParamError on 'model'", "[complete][network]") {
  const StageSpec spec = network_spec();
  const fs::path corrupt = tmp_dir() / "hook_corrupt.onnx";
  write(corrupt, "garbage");
  write(default_card_path(corrupt), card_text(32, 32, "  depth: {}\n"));
  std::map<std::string, ParamValue, std::less<>> v{{"model", corrupt.string()}, {"on_size_mismatch", std::string("card")},
                                                   {"keep_measured", true}, {"report_ms", true}};
  PortTypes types;
  types.inputs = {{"rgb", "RgbImage"}, {"depth", "DepthImage"}};  // as wired in a pipeline
  // The ParamError the check hook throws for v: its key and message (an empty key: none thrown).
  const auto check_error = [&]() -> std::pair<std::string, std::string> {
    try {
      spec.check(Params(v), types);
    } catch (const ParamError& e) {
      return {std::string(e.key()), e.what()};
    }
    return {};
  };
  const auto [corrupt_key, corrupt_what] = check_error();
  CHECK(corrupt_key == "model");
  CHECK_THAT(corrupt_what, Catch::Matchers::StartsWith("cannot load ONNX model"));
  const fs::path good = prior_model(32, 32, "hook_good", false);
  write(default_card_path(good), card_text(32, 32, "  depth: {}\n"));
  v["model"] = good.string();
  CHECK_NOTHROW(spec.check(Params(v), types));
  v["lower_bound_scales"] = 1.0;  // the card has no laplace_scale output
  const auto [bound_key, bound_what] = check_error();
  CHECK(bound_key == "lower_bound_scales");
  CHECK_THAT(bound_what, Catch::Matchers::Contains("laplace_scale"));
  v.erase("lower_bound_scales");
  v["measured_min_scale"] = true;  // no laplace_scale output either
  const auto [min_key, min_what] = check_error();
  CHECK(min_key == "measured_min_scale");
  CHECK_THAT(min_what, Catch::Matchers::Contains("laplace_scale"));
}
