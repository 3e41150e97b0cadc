// sparsify.gradient: kept fraction = phi before dilation, dilation and z_max honoured, ties.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "augplan/params.hpp"
#include "depth_test_data.hpp"
#include "augplan/sparsify/gradient_sparsifier.hpp"
#include "augplan/sparsify/kth_largest.hpp"
#include "augplan/rng.hpp"

using namespace augplan;
using namespace augplan::sparsify;
using augplan::test::Frame;

namespace {

// Blurred Sobel magnitude, as the sparsifier computes it (for checking the selection).
cv::Mat magnitude_of(const Image<std::uint8_t>& bgr, double sigma) {
  cv::Mat grey, f, gx, gy, mag;
  cv::cvtColor(as_mat(bgr), grey, cv::COLOR_BGR2GRAY);
  grey.convertTo(f, CV_32F);
  const int ks = 2 * static_cast<int>(std::ceil(3 * sigma)) + 1;
  cv::GaussianBlur(f, f, cv::Size(ks, ks), sigma, sigma, cv::BORDER_REFLECT_101);
  cv::Sobel(f, gx, CV_32F, 1, 0, 3, 1, 0, cv::BORDER_REFLECT_101);
  cv::Sobel(f, gy, CV_32F, 0, 1, 3, 1, 0, cv::BORDER_REFLECT_101);
  cv::magnitude(gx, gy, mag);
  return mag;
}

Image<std::uint8_t> grey_of(const Image<std::uint8_t>& bgr) {
  cv::Mat g;
  cv::cvtColor(as_mat(bgr), g, cv::COLOR_BGR2GRAY);
  return to_image<std::uint8_t>(g);
}

// Checks the fraction, the selection (everything kept has a magnitude >= everything dropped)
// and that the dilated mask is exactly the 3x3 dilation of the pre-dilation mask.
void check_textured(const Frame& f, double phi, const char* what) {
  INFO(what << ", phi = " << phi);
  GradientSparsifyParams p;
  p.phi = phi;
  const GradientSparsifyResult r = gradient_sparsify(f.bgr, f.depth, p, 7);
  CHECK(r.mask_fraction == Approx(phi).margin(0.01 * phi));
  CHECK(r.dilated_fraction > r.mask_fraction);
  CHECK(r.dilated_fraction <= 9 * r.mask_fraction);

  Image<std::uint8_t> before;
  const double t = gradient_mask(grey_of(f.bgr), phi, p.blur_sigma, p.blur_kernel, 7, before);
  CHECK(t == Approx(r.threshold));
  const cv::Mat mag = magnitude_of(f.bgr, p.blur_sigma);
  double min_in = 1e30, max_out = -1;
  for (int y = 0; y < mag.rows; ++y)
    for (int x = 0; x < mag.cols; ++x) {
      const float m = mag.at<float>(y, x);
      if (before.at(x, y)) min_in = std::min<double>(min_in, m);
      else max_out = std::max<double>(max_out, m);
    }
  CHECK(min_in >= max_out - 1e-4);
  cv::Mat dil;
  cv::dilate(as_mat(before), dil, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
  CHECK(cv::countNonZero(dil != as_mat(r.mask)) == 0);
  // Output depth: exactly the input where mask && valid && z <= 6 m, else 0.
  std::size_t bad = 0;
  for (int y = 0; y < f.depth.height(); ++y)
    for (int x = 0; x < f.depth.width(); ++x) {
      const float z = f.depth.at(x, y);
      const float expect = (r.mask.at(x, y) && z > 0 && z <= 6.0f) ? z : 0.0f;
      bad += r.depth.at(x, y) != expect;
    }
  CHECK(bad == 0);
  std::printf("%s phi=%.2f: mask %.4f, dilated %.4f, kept %.4f of all pixels (%.4f of valid), threshold %.2f\n",
              what, phi, r.mask_fraction, r.dilated_fraction, r.kept_fraction, r.kept_of_valid, r.threshold);
}

}  // namespace

TEST_CASE("gradient: kept fraction = phi before dilation on real 7-Scenes and TUM images", "[sparsify][gradient]") {
  AUGPLAN_REQUIRE_SHARED_DATA();
  const Frame seven = test::seven_scenes_frame(150);
  const Frame tum = test::tum_frame();
  for (double phi : {0.05, 0.25, 0.5}) {
    check_textured(seven, phi, "7-Scenes frame 150");
    check_textured(tum, phi, "TUM frame");
  }
}

TEST_CASE("gradient: kept fraction = phi on a synthetic checkerboard + noise image", "[sparsify][gradient]") {
  Frame f{test::checker_noise(320, 240, 3), Image<float>(320, 240, 1, 2.0f)};
  for (double phi : {0.1, 0.25}) check_textured(f, phi, "checkerboard+noise");
}

TEST_CASE("gradient: a textureless image keeps exactly phi, spread over the image", "[sparsify][gradient]") {
  // Every magnitude ties at 0: the seeded tie-break must select exactly round(phi N) pixels.
  Image<std::uint8_t> flat(320, 240, 3, 128);
  Image<float> depth(320, 240, 1, 3.0f);
  GradientSparsifyParams p;
  p.dilate = false;
  const GradientSparsifyResult r = gradient_sparsify(flat, depth, p, 11);
  CHECK(r.mask_fraction == Approx(0.25).margin(1e-9));
  CHECK(r.dilated_fraction == r.mask_fraction);
  CHECK(r.kept_fraction == r.mask_fraction);
  // Each 80x60 block holds about 25 % (binomial sd ~ 0.6 %).
  for (int by = 0; by < 4; ++by)
    for (int bx = 0; bx < 4; ++bx) {
      const cv::Mat block = as_mat(r.mask)(cv::Rect(bx * 80, by * 60, 80, 60));
      CHECK(cv::countNonZero(block) / 4800.0 == Approx(0.25).margin(0.04));
    }
  // Deterministic per seed, different for another seed.
  CHECK(gradient_sparsify(flat, depth, p, 11).mask == r.mask);
  CHECK(!(gradient_sparsify(flat, depth, p, 12).mask == r.mask));
  // With dilation on, a flat image's dilated mask grows but phi before dilation still holds.
  p.dilate = true;
  const GradientSparsifyResult d = gradient_sparsify(flat, depth, p, 11);
  CHECK(d.mask_fraction == Approx(0.25).margin(1e-9));
  CHECK(d.dilated_fraction > 0.8);
}

TEST_CASE("gradient: z_max hard cut, z_min, dilation switch and edge values of phi", "[sparsify][gradient]") {
  // Depth ramp 0.5 .. 10 m over the columns, checkerboard texture everywhere.
  Image<std::uint8_t> img = test::checker_noise(160, 120, 5);
  Image<float> depth(160, 120);
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 160; ++x) depth.at(x, y) = 0.5f + 9.5f * x / 159.0f;
  depth.at(10, 10) = 0.0f;  // invalid stays invalid
  GradientSparsifyParams p;
  p.phi = 0.5;
  GradientSparsifyResult r = gradient_sparsify(img, depth, p);
  float max_kept = 0;
  for (float z : r.depth.storage()) max_kept = std::max(max_kept, z);
  CHECK(max_kept <= 6.0f);
  CHECK(max_kept > 5.9f);
  CHECK(r.depth.at(10, 10) == 0.0f);
  p.z_max = 3.0;
  p.z_min = 1.0;
  r = gradient_sparsify(img, depth, p);
  for (float z : r.depth.storage()) CHECK((z == 0.0f || (z >= 1.0f && z <= 3.0f)));

  p = {};
  p.dilate = false;
  r = gradient_sparsify(img, depth, p);
  CHECK(r.dilated_fraction == r.mask_fraction);
  p.phi = 0.0;
  CHECK(gradient_sparsify(img, depth, p).kept_fraction == 0.0);
  p.phi = 1.0;
  p.z_max = 100;
  CHECK(gradient_sparsify(img, depth, p).kept_fraction == Approx(1.0 - 1.0 / (160 * 120)));
}

TEST_CASE("gradient: colour at another resolution is resized, bad inputs are refused", "[sparsify][gradient]") {
  Image<std::uint8_t> big = test::checker_noise(320, 240, 9);
  Image<float> depth(160, 120, 1, 2.0f);
  const GradientSparsifyResult r = gradient_sparsify(big, depth, GradientSparsifyParams{});
  CHECK(r.depth.width() == 160);
  CHECK(r.mask_fraction == Approx(0.25).margin(0.0025));
  Image<std::uint8_t> wide(400, 120, 3, 0);
  CHECK_THROWS_WITH(gradient_sparsify(wide, depth, GradientSparsifyParams{}),
                    "sparsify.gradient: colour image 400x120 and depth image 160x120 have different aspect ratios");
  GradientSparsifyParams p;
  p.blur_kernel = 4;
  CHECK_THROWS_AS(gradient_sparsify(big, depth, p), ParamError);
}

TEST_CASE("kth_largest: the value nth_element selects, with ties, negatives and zeros", "[sparsify][gradient]") {
  Rng rng(21);
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t n = 1 + rng.below(trial < 250 ? 3000 : 80000);
    std::vector<float> v(n);
    const int kind = trial % 4;
    for (float& x : v) {
      if (kind == 0) x = static_cast<float>(rng.uniform(0.0, 400.0));                 // gradient magnitudes
      else if (kind == 1) x = static_cast<float>(rng.below(7));                        // many ties, zeros
      else if (kind == 2) x = static_cast<float>(rng.normal(0.0, 1.0) * 1e-3);         // negatives near 0
      else x = static_cast<float>(std::ldexp(rng.uniform(0.5, 1.0), int(rng.below(200)) - 100));  // wide range
    }
    const std::size_t k = 1 + rng.below(n);
    std::vector<float> sorted = v;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(k - 1), sorted.end(),
                     std::greater<float>());
    INFO("trial " << trial << " n " << n << " k " << k);
    REQUIRE(kth_largest(v.data(), n, k) == sorted[k - 1]);
  }
  const float one[] = {2.5f};
  CHECK(kth_largest(one, 1, 1) == 2.5f);
  CHECK_THROWS_AS(kth_largest(one, 1, 0), std::invalid_argument);
  CHECK_THROWS_AS(kth_largest(one, 1, 2), std::invalid_argument);
}
