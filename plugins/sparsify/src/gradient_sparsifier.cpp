#include "augplan/sparsify/gradient_sparsifier.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "augplan/opencv_bridge.hpp"
#include "augplan/params.hpp"
#include "augplan/sparsify/kth_largest.hpp"

namespace augplan::sparsify {

void GradientSparsifyParams::validate() const {
  if (!(phi >= 0.0 && phi <= 1.0)) throw ParamError("phi", "must be in [0, 1], got " + std::to_string(phi));
  if (!(blur_sigma >= 0.0)) throw ParamError("blur_sigma", "must be >= 0");
  if (blur_kernel < 0 || (blur_kernel > 0 && blur_kernel % 2 == 0))
    throw ParamError("blur_kernel", "must be 0 (from sigma) or an odd size, got " + std::to_string(blur_kernel));
  if (blur_kernel == 0 && blur_sigma == 0.0) {
    // No blur at all is allowed (sigma 0, kernel 0).
  }
  if (dilation_kernel < 1 || dilation_kernel % 2 == 0)
    throw ParamError("dilation_kernel", "must be an odd size >= 1, got " + std::to_string(dilation_kernel));
  if (!(z_min >= 0.0)) throw ParamError("z_min", "must be >= 0");
  if (!(z_max > z_min)) throw ParamError("z_max", "must be greater than z_min");
}

namespace {

// SplitMix64 finaliser: a fixed, platform-independent hash for the tie-breaking order.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

cv::Mat grey_of(const Image<std::uint8_t>& img, int width, int height) {
  const cv::Mat src = as_mat(img);
  cv::Mat grey;
  if (img.channels() == 3) cv::cvtColor(src, grey, cv::COLOR_BGR2GRAY);
  else if (img.channels() == 1) grey = src;
  else throw std::invalid_argument("sparsify.gradient: rgb image has " + std::to_string(img.channels()) +
                                   " channels, expected 3 (BGR) or 1 (grey)");
  if (grey.cols == width && grey.rows == height) return grey;
  const double ar_img = static_cast<double>(grey.cols) / grey.rows;
  const double ar_depth = static_cast<double>(width) / height;
  if (std::abs(ar_img / ar_depth - 1.0) > 0.01)
    throw std::invalid_argument("sparsify.gradient: colour image " + std::to_string(grey.cols) + "x" +
                                std::to_string(grey.rows) + " and depth image " + std::to_string(width) + "x" +
                                std::to_string(height) + " have different aspect ratios");
  cv::Mat resized;
  cv::resize(grey, resized, cv::Size(width, height), 0, 0, cv::INTER_AREA);
  return resized;
}

double mask_from_grey(const cv::Mat& grey, double phi, double sigma, int kernel, std::uint64_t seed,
                      cv::Mat& mask) {
  const int n = grey.rows * grey.cols;
  mask = cv::Mat::zeros(grey.size(), CV_8U);
  const auto k = static_cast<std::size_t>(std::llround(phi * n));
  if (n == 0 || k == 0) return std::numeric_limits<double>::infinity();

  cv::Mat f;
  grey.convertTo(f, CV_32F);
  if (sigma > 0.0 || kernel > 0) {
    const int ks = kernel > 0 ? kernel : 2 * static_cast<int>(std::ceil(3.0 * sigma)) + 1;
    cv::GaussianBlur(f, f, cv::Size(ks, ks), sigma, sigma, cv::BORDER_REFLECT_101);
  }
  cv::Mat gx, gy, mag;
  cv::Sobel(f, gx, CV_32F, 1, 0, 3, 1.0, 0.0, cv::BORDER_REFLECT_101);
  cv::Sobel(f, gy, CV_32F, 0, 1, 3, 1.0, 0.0, cv::BORDER_REFLECT_101);
  cv::magnitude(gx, gy, mag);
  CV_Assert(mag.isContinuous());
  const float* m = mag.ptr<float>();
  auto* out = mask.ptr<std::uint8_t>();
  if (k >= static_cast<std::size_t>(n)) {
    mask.setTo(255);
    return 0.0;
  }

  // Threshold t = k-th largest magnitude; keep everything above t, and among the pixels equal
  // to t exactly the (k - #above) with the smallest hash, so the count is exactly k even when
  // most of the image has the same (e.g. zero) gradient.
  const float t = kth_largest(m, static_cast<std::size_t>(n), k);
  std::size_t above = 0;
  std::vector<std::uint32_t> ties;
  for (int i = 0; i < n; ++i) {
    if (m[i] > t) {
      out[i] = 255;
      ++above;
    } else if (m[i] == t) {
      ties.push_back(static_cast<std::uint32_t>(i));
    }
  }
  const std::size_t need = k - above;  // 1 <= need <= ties.size()
  if (need < ties.size()) {
    std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(ties.size());
    for (std::size_t j = 0; j < ties.size(); ++j) keyed[j] = {mix(ties[j] ^ mix(seed)), ties[j]};
    std::nth_element(keyed.begin(), keyed.begin() + static_cast<std::ptrdiff_t>(need - 1), keyed.end());
    for (std::size_t j = 0; j < need; ++j) out[keyed[j].second] = 255;
  } else {
    for (auto i : ties) out[i] = 255;
  }
  return t;
}

}  // namespace

double gradient_mask(const Image<std::uint8_t>& grey, double phi, double blur_sigma, int blur_kernel,
                     std::uint64_t tie_seed, Image<std::uint8_t>& mask) {
  if (grey.channels() != 1) throw std::invalid_argument("gradient_mask: expected a 1-channel image");
  cv::Mat m;
  const double t = mask_from_grey(as_mat(grey), phi, blur_sigma, blur_kernel, tie_seed, m);
  mask = to_image<std::uint8_t>(m);
  return t;
}

GradientSparsifyResult gradient_sparsify(const Image<std::uint8_t>& bgr, const Image<float>& depth,
                                         const GradientSparsifyParams& p, std::uint64_t tie_seed) {
  p.validate();
  if (bgr.empty() || depth.empty()) throw std::invalid_argument("sparsify.gradient: empty rgb or depth image");
  const cv::Mat grey = grey_of(bgr, depth.width(), depth.height());
  cv::Mat mask;
  GradientSparsifyResult r;
  r.threshold = mask_from_grey(grey, p.phi, p.blur_sigma, p.blur_kernel, tie_seed, mask);
  const double n = static_cast<double>(depth.width()) * depth.height();
  r.mask_fraction = cv::countNonZero(mask) / n;
  if (p.dilate && p.dilation_kernel > 1) {
    const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(p.dilation_kernel, p.dilation_kernel));
    cv::dilate(mask, mask, kernel, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  }
  r.dilated_fraction = cv::countNonZero(mask) / n;

  r.depth = Image<float>(depth.width(), depth.height());
  const auto z_min = static_cast<float>(p.z_min), z_max = static_cast<float>(p.z_max);
  std::size_t valid_in = 0, kept = 0;
  const float* in = depth.data();
  const std::uint8_t* mk = mask.ptr<std::uint8_t>();
  float* out = r.depth.data();
  for (std::size_t i = 0; i < depth.size(); ++i) {
    const float z = in[i];
    const bool valid = z > 0.0f && std::isfinite(z);
    valid_in += valid;
    if (valid && mk[i] && z >= z_min && z <= z_max) {
      out[i] = z;
      ++kept;
    }
  }
  r.kept_fraction = kept / n;
  r.kept_of_valid = valid_in ? static_cast<double>(kept) / valid_in : 0.0;
  r.mask = to_image<std::uint8_t>(mask);
  return r;
}

}  // namespace augplan::sparsify
