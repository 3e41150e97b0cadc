// augplan_depth_bench — median ms/frame at 320x240 on real 7-Scenes frames (resized) of
// sparsify.gradient, complete.nearest, complete.ip_basic and (given --model) complete.network.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <thread>
#include <vector>

#include "augplan/opencv_bridge.hpp"
#include "augplan/sparsify/gradient_sparsifier.hpp"
#include "augplan/complete/ip_basic.hpp"
#include "augplan/complete/nearest_fill.hpp"
#include "augplan/complete/network_completer.hpp"

using namespace augplan;
namespace fs = std::filesystem;

namespace {

struct Frame {
  Image<std::uint8_t> bgr;
  Image<float> depth, sparse;
};

double median_ms(int reps, const std::vector<Frame>& frames, const std::function<void(const Frame&)>& fn) {
  std::vector<double> t;
  for (int r = 0; r < reps; ++r)
    for (const auto& f : frames) {
      const auto t0 = std::chrono::steady_clock::now();
      fn(f);
      t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
  std::nth_element(t.begin(), t.begin() + t.size() / 2, t.end());
  return t[t.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Depth sparsification / completion timing at 320x240 (median ms/frame)"};
  std::string data = (fs::path(AUGPLAN_SHARED_DATA) / "7scenes_redkitchen_50").lexically_normal().string();
  std::string model, card;
  int frames_n = 10, reps = 5;
  app.add_option("--data", data, "7-Scenes folder with frame-*.color.png / frame-*.depth.png");
  app.add_option("--model", model, "ONNX model for complete.network (card next to it, or --card)");
  app.add_option("--card", card, "model card (default: <model>.yaml)");
  app.add_option("--frames", frames_n, "frames to use")->check(CLI::PositiveNumber);
  app.add_option("--reps", reps, "passes over the frames")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);

  std::vector<Frame> frames;
  for (int n = 150; n < 200 && static_cast<int>(frames.size()) < frames_n; n += 5) {
    char stem[64];
    std::snprintf(stem, sizeof stem, "frame-%06d", n);
    cv::Mat c = cv::imread((fs::path(data) / (std::string(stem) + ".color.png")).string(), cv::IMREAD_COLOR);
    cv::Mat d = cv::imread((fs::path(data) / (std::string(stem) + ".depth.png")).string(), cv::IMREAD_UNCHANGED);
    if (c.empty() || d.empty()) continue;
    cv::resize(c, c, cv::Size(320, 240), 0, 0, cv::INTER_AREA);
    cv::resize(d, d, cv::Size(320, 240), 0, 0, cv::INTER_NEAREST);
    cv::Mat df;
    d.convertTo(df, CV_32F, 1e-3);
    Frame f{to_image<std::uint8_t>(c), to_image<float>(df), {}};
    f.sparse = sparsify::gradient_sparsify(f.bgr, f.depth, {}, 1).depth;
    frames.push_back(std::move(f));
  }
  if (frames.empty()) {
    std::fprintf(stderr, "no frames found in %s\n", data.c_str());
    return 1;
  }
  std::printf("%zu real 7-Scenes frames resized to 320x240, %d passes, 1 thread of %u\n", frames.size(), reps,
              std::max(1u, std::thread::hardware_concurrency()));
  std::printf("%-20s %14s\n", "stage", "median ms/frame");
  const sparsify::GradientSparsifyParams gp;
  const complete::IpBasicParams ip;
  auto row = [](const char* name, double ms) { std::printf("%-20s %14.3f\n", name, ms); };
  row("sparsify.gradient", median_ms(reps, frames, [&](const Frame& f) { sparsify::gradient_sparsify(f.bgr, f.depth, gp, 1); }));
  row("complete.nearest", median_ms(reps, frames, [&](const Frame& f) { complete::nearest_fill(f.sparse); }));
  row("complete.ip_basic", median_ms(reps, frames, [&](const Frame& f) { complete::ip_basic_complete(f.sparse, ip); }));
  if (model.empty()) {
    std::printf("%-20s %14s\n", "complete.network", "skipped (no --model given)");
    return 0;
  }
  try {
    complete::NetworkCompleter net(complete::load_model_card(card.empty() ? complete::default_card_path(model) : fs::path(card), model));
    net.run(frames[0].bgr, frames[0].sparse, true);  // warm-up
    const double plain = median_ms(reps, frames, [&](const Frame& f) { net.run(f.bgr, f.sparse, true); });
    row("complete.network", plain);
    complete::RunOptions flip;
    flip.flip_average = true;
    const double mirrored = median_ms(reps, frames, [&](const Frame& f) { net.run(&f.bgr, f.sparse, flip); });
    std::printf("%-20s %14.3f  (%.2fx complete.network)\n", "  flip_average", mirrored, mirrored / plain);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "complete.network: %s\n", e.what());
    return 1;
  }
  return 0;
}
