#include "augplan/complete/scale_calibration.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace augplan::complete {

double ScaleCalibration::factor(double raw_b) const {
  if (b.empty()) return 1.0;
  if (!(raw_b > b.front())) return scale.front();  // also NaN: the floor value
  if (raw_b >= b.back()) return scale.back();
  // First centre above raw_b; raw_b lies in [b[k-1], b[k]).
  const std::size_t k = static_cast<std::size_t>(std::upper_bound(b.begin(), b.end(), raw_b) - b.begin());
  const double t = (std::log(raw_b) - std::log(b[k - 1])) / (std::log(b[k]) - std::log(b[k - 1]));
  return scale[k - 1] + t * (scale[k] - scale[k - 1]);
}

void ScaleCalibration::apply(Image<float>& b_image) const {
  if (b.empty()) return;
  // factor() per pixel, with the centres' logarithms taken once per frame: one log per pixel
  // (76 800 per 320x240 frame) instead of three.
  std::vector<double> log_b(b.size());
  for (std::size_t i = 0; i < b.size(); ++i) log_b[i] = std::log(b[i]);
  for (float& v : b_image.storage()) {
    double f;
    if (!(v > b.front())) {
      f = scale.front();
    } else if (v >= b.back()) {
      f = scale.back();
    } else {
      const std::size_t k = static_cast<std::size_t>(std::upper_bound(b.begin(), b.end(), v) - b.begin());
      const double t = (std::log(static_cast<double>(v)) - log_b[k - 1]) / (log_b[k] - log_b[k - 1]);
      f = scale[k - 1] + t * (scale[k] - scale[k - 1]);
    }
    v = static_cast<float>(v * f);
  }
}

}  // namespace augplan::complete
