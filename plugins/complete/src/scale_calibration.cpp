#include "augplan/complete/scale_calibration.hpp"

#include <algorithm>
#include <cmath>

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
  for (float& v : b_image.storage()) v = static_cast<float>(v * factor(v));
}

}  // namespace augplan::complete
