// eval.depth metrics on hand-computed images, and Laplace calibration on sampled errors.
#include <catch2/catch.hpp>
#include <cmath>

#include "augplan/messages.hpp"
#include "augplan/rng.hpp"
#include "augplan/world_model.hpp"
#include "depth_metrics.hpp"

using namespace augplan;
using namespace augplan::eval_depth;

TEST_CASE("metrics: hand-computed values, misses, near/far and unobserved splits", "[eval_depth]") {
  // truth:  1, 2, 8, 0(unknown) ; pred: 1.1, 0(miss), 6, 5 ; sparse valid at pixel 0.
  Image<float> truth(4, 1), pred(4, 1), sparse(4, 1);
  truth.at(0, 0) = 1, truth.at(1, 0) = 2, truth.at(2, 0) = 8, truth.at(3, 0) = 0;
  pred.at(0, 0) = 1.1f, pred.at(1, 0) = 0, pred.at(2, 0) = 6, pred.at(3, 0) = 5;
  sparse.at(0, 0) = 1;
  EvalOptions opt;  // z_max 6
  const FrameEval f = evaluate_frame(pred, truth, &sparse, nullptr, opt);
  CHECK(f.all.gt == 3);
  CHECK(f.all.missing == 1);
  CHECK(f.all.n == 2);
  CHECK(f.all.missing_fraction() == Approx(1.0 / 3));
  CHECK(f.all.rmse() == Approx(std::sqrt((0.01 + 4.0) / 2)).epsilon(1e-6));
  CHECK(f.all.mae() == Approx((0.1 + 2.0) / 2).epsilon(1e-6));
  CHECK(f.all.rel_mean() == Approx((0.1 / 1 + 2.0 / 8) / 2).epsilon(1e-6));
  CHECK(f.all.delta(1) == 0.5);   // 1.1 ok; 8/6 = 1.33 > 1.25
  CHECK(f.all.delta(2) == 1.0);   // 1.33 < 1.5625
  CHECK(f.all.bias() == Approx((0.1 - 2.0) / 2).epsilon(1e-6));  // signed: +0.1 and -2
  CHECK(f.far.bias() == Approx(-2.0));
  CHECK(f.near.gt == 2);
  CHECK(f.near.n == 1);
  CHECK(f.far.gt == 1);
  CHECK(f.far.rmse() == Approx(2.0));
  CHECK(f.unobserved.gt == 2);    // pixels 1 and 2
  CHECK(f.unobserved.rmse() == Approx(2.0));
  Metrics m;
  f.write(m, "");
  CHECK(*m.value("rmse") == Approx(f.all.rmse()));
  CHECK(*m.value("unobserved.missing_fraction") == Approx(0.5));
  CHECK(*m.value("unobserved.bias") == Approx(-2.0));
  CHECK(std::isnan(*m.value("unobserved_near.rmse")));  // no pixel with both
  CHECK(!m.value("calib.nll"));
  CHECK_THROWS_WITH(evaluate_frame(Image<float>(3, 1), truth, nullptr, nullptr, opt),
                    "eval.depth: prediction is 3x1, truth is 4x1");
}

TEST_CASE("metrics: bias and too_far_10cm say which way a surface was misplaced", "[eval_depth]") {
  // truth 2 m everywhere; predictions 2.3 (30 cm too far), 1.5 (too near), 2.05 (5 cm far),
  // 2.5 (too far), 0 (miss).
  Image<float> truth(5, 1, 1, 2.0f), pred(5, 1);
  const float p[] = {2.3f, 1.5f, 2.05f, 2.5f, 0.0f};
  for (int x = 0; x < 5; ++x) pred.at(x, 0) = p[x];
  const FrameEval f = evaluate_frame(pred, truth, nullptr, nullptr, EvalOptions{});
  CHECK(f.all.n == 4);
  CHECK(f.all.bias() == Approx((0.3 - 0.5 + 0.05 + 0.5) / 4).epsilon(1e-5));
  CHECK(f.all.too_far_fraction() == 0.5);  // 2.3 and 2.5; too near never counts
  CHECK(f.all.too_near_fraction() == 0.25);  // 1.5
  FrameEval twice = f;
  twice.merge(f);
  CHECK(twice.all.too_far == 4);
  CHECK(twice.all.bias() == Approx(f.all.bias()));
  Metrics m;
  f.write(m, "");
  CHECK(*m.value("too_far_10cm") == 0.5);
  CHECK(*m.value("too_near_10cm") == 0.25);
  CHECK(*m.value("near.bias") == Approx(f.all.bias()));
  CHECK(std::isnan(*m.value("far.bias")));  // no far pixel
}

TEST_CASE("metrics: a calibrated Laplace scale gives mean |e| = mean b per bin and the Laplace NLL", "[eval_depth][calibration]") {
  // b takes 4 values; errors ~ Laplace(0, b) (difference of two exponentials).
  const int w = 400, h = 400;
  Image<float> truth(w, h, 1, 10.0f), pred(w, h), scale(w, h), half(w, h);
  Rng rng(5);
  const float bs[] = {0.02f, 0.06f, 0.2f, 0.6f};
  double expected_nll = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float b = bs[(x + y) % 4];
      const double e = b * (-std::log(1 - rng.uniform()) + std::log(1 - rng.uniform()));
      pred.at(x, y) = static_cast<float>(10.0 + e);
      scale.at(x, y) = b;
      half.at(x, y) = b / 2;
      expected_nll += 1.0 + std::log(2.0 * b);
    }
  expected_nll /= w * h;
  EvalOptions opt;
  opt.bins = 8;
  const FrameEval f = evaluate_frame(pred, truth, nullptr, &scale, opt);
  CHECK(f.calib.n == w * h);
  int used = 0;
  for (int k = 0; k < opt.bins; ++k) {
    if (!f.calib.count[k]) continue;
    ++used;
    const double mean_e = f.calib.sum_abs[k] / f.calib.count[k], mean_b = f.calib.sum_b[k] / f.calib.count[k];
    CHECK(mean_e == Approx(mean_b).epsilon(0.02));
  }
  CHECK(used == 4);
  CHECK(f.calib.nll / f.calib.n == Approx(expected_nll).margin(0.01));
  CHECK(f.calib.mean_gap() < 0.005);
  // Over-confident scale (b / 2): the gap is about half the mean b, NLL larger.
  const FrameEval g = evaluate_frame(pred, truth, nullptr, &half, opt);
  CHECK(g.calib.mean_gap() == Approx((0.02 + 0.06 + 0.2 + 0.6) / 4 / 2).epsilon(0.05));
  CHECK(g.calib.nll > f.calib.nll + 0.1 * f.calib.n);
  std::printf("calibration: calibrated NLL %.4f (expected %.4f), gap %.4f m; b/2: NLL %.4f, gap %.4f m\n",
              f.calib.nll / f.calib.n, expected_nll, f.calib.mean_gap(), g.calib.nll / g.calib.n, g.calib.mean_gap());
}

TEST_CASE("metrics: material labels split off the textureless pixels and their calibration", "[eval_depth]") {
  // truth 2 m; pixels 0-1 textured, 2-4 textureless; pixel 4 is 8 m (far); pixel 2 is sparse.
  Image<float> truth(5, 1, 1, 2.0f), pred(5, 1), sparse(5, 1), scale(5, 1, 1, 0.1f);
  Image<std::uint16_t> material(5, 1);
  truth.at(4, 0) = 8.0f;
  const float p[5] = {2.0f, 2.1f, 2.2f, 2.5f, 8.0f};
  for (int i = 0; i < 5; ++i) pred.at(i, 0) = p[i];
  for (int i = 0; i < 5; ++i)
    material.at(i, 0) = static_cast<std::uint16_t>(i < 2 ? Material::Textured : Material::Textureless);
  sparse.at(2, 0) = 2.2f;
  EvalOptions opt;  // z_max 6
  const FrameEval f = evaluate_frame(pred, truth, &sparse, &scale, opt, &material);
  CHECK(f.textureless.n == 3);
  CHECK(f.textureless.mae() == Approx((0.2 + 0.5 + 0.0) / 3).epsilon(1e-6));
  CHECK(f.textureless.bias() == Approx((0.2 + 0.5) / 3).epsilon(1e-6));
  CHECK(f.textureless_unobserved_near.n == 1);  // pixel 3 only: 2 is sparse, 4 is far
  CHECK(f.textureless_unobserved_near.mae() == Approx(0.5).epsilon(1e-6));
  CHECK(f.calib_textureless.n == 3);
  Metrics m;
  f.write(m, "");
  CHECK(*m.value("textureless.too_far_10cm") == Approx(2.0 / 3));
  CHECK(*m.value("textureless_unobserved_near.pixels") == 1);
  CHECK(*m.value("calib_textureless.pixels") == 3);
  // Without labels nothing textureless is written; a label image of another size is refused.
  Metrics plain;
  evaluate_frame(pred, truth, &sparse, &scale, opt).write(plain, "");
  CHECK(!plain.value("textureless.rmse"));
  CHECK(!plain.value("calib_textureless.nll"));
  const Image<std::uint16_t> small(4, 1);
  CHECK_THROWS_WITH(evaluate_frame(pred, truth, &sparse, &scale, opt, &small),
                    "eval.depth: material is 4x1, truth is 5x1");
}
