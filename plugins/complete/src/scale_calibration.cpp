#include "augplan/complete/scale_calibration.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace augplan::complete {

namespace {

std::vector<double> logs(const std::vector<double>& v) {
  std::vector<double> out(v.size());
  std::transform(v.begin(), v.end(), out.begin(), [](double x) { return std::log(x); });
  return out;
}

/// factor() with the centres' logarithms given, so that a frame takes them once, not per pixel.
double factor_at(const ScaleCalibration& c, const std::vector<double>& log_b, double raw_b) {
  if (!(raw_b > c.b.front())) return c.scale.front();  // also NaN: the floor value
  if (raw_b >= c.b.back()) return c.scale.back();
  // First centre above raw_b; raw_b lies in [b[k-1], b[k]).
  const std::size_t k = static_cast<std::size_t>(std::upper_bound(c.b.begin(), c.b.end(), raw_b) - c.b.begin());
  const double t = (std::log(raw_b) - log_b[k - 1]) / (log_b[k] - log_b[k - 1]);
  return c.scale[k - 1] + t * (c.scale[k] - c.scale[k - 1]);
}

}  // namespace

double ScaleCalibration::factor(double raw_b) const {
  if (b.empty()) return 1.0;
  return factor_at(*this, logs(b), raw_b);
}

void ScaleCalibration::apply(Image<float>& b_image) const {
  if (b.empty()) return;
  const std::vector<double> log_b = logs(b);
  for (float& v : b_image.storage()) v = static_cast<float>(v * factor_at(*this, log_b, v));
}

}  // namespace augplan::complete
