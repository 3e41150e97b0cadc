// eval.depth's calibration summaries on hand-made frames: calib.ece (binned |mean|e| - mean b|),
// calib.ratio_max (worst mean|e| / mean b over bins with >= 1 % of the pixels) and
// calib.interval_ece (Laplace central intervals |e| <= b ln(1/(1-p)), p = 0.1 .. 0.9).
#include <catch2/catch.hpp>
#include <cmath>

#include "augplan/messages.hpp"
#include "augplan/testing/stage_runner.hpp"
#include "depth_metrics.hpp"

using namespace augplan;
using namespace augplan::eval_depth;

namespace {

// One row: truth 1 m everywhere, prediction 1 + e[i], scale b[i].
struct Row {
  Image<float> truth, pred, scale;
  explicit Row(const std::vector<double>& e, const std::vector<double>& b)
      : truth(static_cast<int>(e.size()), 1, 1, 1.0f), pred(truth.width(), 1), scale(truth.width(), 1) {
    for (int i = 0; i < truth.width(); ++i) {
      pred.at(i, 0) = static_cast<float>(1.0 + e[i]);
      scale.at(i, 0) = static_cast<float>(b[i]);
    }
  }
};

}  // namespace

TEST_CASE("ece: |e| = b everywhere is calibrated in the bins: ece 0, ratio 1, but its intervals are not", "[eval_depth][ece]") {
  // b = 0.25 and 0.5 m (two bins); 1 + b is exact in float, so |e| = b exactly.
  std::vector<double> b;
  for (int i = 0; i < 100; ++i) b.push_back(i % 2 ? 0.25 : 0.5);
  const Row r(b, b);
  const FrameEval f = evaluate_frame(r.pred, r.truth, nullptr, &r.scale, EvalOptions{});
  CHECK(f.calib.mean_gap() == 0.0);
  CHECK(f.calib.ratio_max() == 1.0);
  // |e| / b = 1 is inside the p interval iff ln(1/(1-p)) >= 1, i.e. p >= 1 - 1/e = 0.632:
  // fractions 0 for p = 0.1 .. 0.6 and 1 for 0.7 .. 0.9.
  const double expect = (0.1 + 0.2 + 0.3 + 0.4 + 0.5 + 0.6 + 0.3 + 0.2 + 0.1) / 9;
  CHECK(f.calib.interval_ece() == Approx(expect).epsilon(1e-12));
  Metrics m;
  f.write(m, "");
  CHECK(*m.value("calib.ece") == 0.0);
  CHECK(*m.value("calib.mean_gap") == 0.0);
  CHECK(*m.value("calib.ratio_max") == 1.0);
  CHECK(*m.value("calib.interval_ece") == Approx(expect));
}

TEST_CASE("ece: errors at the Laplace quantiles give interval_ece 0, zero errors give the mean of 1 - p", "[eval_depth][ece]") {
  // |e| = b ln(1/(1-q)) at q = 0.05, 0.15, ..., 0.95: a fraction p of them within every p interval.
  std::vector<double> e, b;
  for (int k = 0; k < 10; ++k) {
    const double q = 0.05 + 0.1 * k;
    b.push_back(0.125);
    e.push_back((k % 2 ? -1 : 1) * 0.125 * std::log(1.0 / (1.0 - q)));
  }
  const Row quantiles(e, b);
  const FrameEval f = evaluate_frame(quantiles.pred, quantiles.truth, nullptr, &quantiles.scale, EvalOptions{});
  CHECK(f.calib.interval_ece() == Approx(0.0).margin(1e-12));
  for (std::size_t j = 0; j < f.calib.within.size(); ++j) CHECK(f.calib.within[j] == static_cast<std::int64_t>(j + 1));

  // Perfect depth: every pixel inside every interval, gap = mean b, ratio 0.
  const Row exact(std::vector<double>(10, 0.0), b);
  const FrameEval g = evaluate_frame(exact.pred, exact.truth, nullptr, &exact.scale, EvalOptions{});
  CHECK(g.calib.interval_ece() == Approx((0.9 + 0.8 + 0.7 + 0.6 + 0.5 + 0.4 + 0.3 + 0.2 + 0.1) / 9));
  CHECK(g.calib.mean_gap() == Approx(0.125));
  CHECK(g.calib.ratio_max() == 0.0);
}

TEST_CASE("ece: ratio_max skips bins under 1 % of the pixels, ece weights bins by their count", "[eval_depth][ece]") {
  // 990 calibrated pixels at b = 0.0625, 10 at b = 1 with |e| = 3 b (exactly 1 %): ratio 3.
  auto frame = [](int bad) {
    std::vector<double> e, b;
    for (int i = 0; i < 1000 - bad; ++i) e.push_back(0.0625), b.push_back(0.0625);
    for (int i = 0; i < bad; ++i) e.push_back(3.0), b.push_back(1.0);
    return Row(e, b);
  };
  const Row one_percent = frame(10);
  const FrameEval f = evaluate_frame(one_percent.pred, one_percent.truth, nullptr, &one_percent.scale, EvalOptions{});
  CHECK(f.calib.ratio_max() == Approx(3.0));
  CHECK(f.calib.mean_gap() == Approx(10 * 2.0 / 1000));  // only the bad bin has a gap (2 m)
  const Row few = frame(9);  // 0.9 %: ignored by ratio_max, still in the ece
  const FrameEval g = evaluate_frame(few.pred, few.truth, nullptr, &few.scale, EvalOptions{});
  CHECK(g.calib.ratio_max() == Approx(1.0));
  CHECK(g.calib.mean_gap() == Approx(9 * 2.0 / 1000));
}

TEST_CASE("ece: eval.depth reports ece, ratio_max and interval_ece per frame, for unobserved pixels and in the run", "[eval_depth][ece][harness]") {
  using augplan::testing::StageRunner;
  using augplan::testing::StageSetup;
  StageRunner runner(StageSetup("eval.depth"));
  auto image = [](std::vector<float> v) {
    auto d = std::make_shared<DepthImage>();
    d->depth = Image<float>(static_cast<int>(v.size()), 1, 1, 0.0f);
    for (std::size_t i = 0; i < v.size(); ++i) d->depth.at(static_cast<int>(i), 0) = v[i];
    return d;
  };
  // Frame 1: |e| = b = 0.5 on both pixels, pixel 0 measured. Frame 2: |e| = 0, b = 0.25.
  for (const auto& [e, b] : {std::pair{0.5f, 0.5f}, std::pair{0.0f, 0.25f}}) {
    auto pred = image({1.0f + e, 1.0f + e});
    pred->confidence = Image<float>(2, 1, 1, b);
    pred->confidence_kind = "laplace_scale";
    runner.feed("prediction", pred);
    runner.feed("truth", image({1.0f, 1.0f}));
    runner.feed("sparse", image({1.0f, 0.0f}));
    runner.tick();
  }
  CHECK(*runner.metric("calib.ece") == Approx(0.25));  // the second frame
  CHECK(*runner.metric("calib.ratio_max") == 0.0);
  CHECK(*runner.metric("calib.interval_ece") == Approx(0.5));
  CHECK(*runner.metric("calib_unobserved.ece") == Approx(0.25));
  runner.finish();
  // Pooled: two bins (b = 0.5 calibrated, b = 0.25 with gap 0.25), two pixels each.
  CHECK(*runner.metric("pixel.calib.ece") == Approx(0.125));
  CHECK(*runner.metric("pixel.calib.ratio_max") == Approx(1.0));
  // Half the pixels have |e| = b (inside for p >= 0.7), half |e| = 0 (inside always).
  CHECK(*runner.metric("pixel.calib.interval_ece") == Approx((0.4 + 0.3 + 0.2 + 0.1 + 0.0 + 0.1 + 0.3 + 0.2 + 0.1) / 9));
  CHECK(*runner.metric("pixel.calib_unobserved.ece") == Approx(0.125));
  CHECK(*runner.metric("frame_mean.calib.ece") == Approx(0.125));
}
