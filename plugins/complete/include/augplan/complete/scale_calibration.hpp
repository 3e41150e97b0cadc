// Recalibration of a network's Laplace scale b, fitted on held-out real frames
// (tools/train/calibrate.py) and stored in the model card's `calibration:` block:
// b_out = b * scale(b), scale piecewise-linear in log(b) between the centres, constant outside.
#pragma once

#include <string>
#include <vector>

#include "augplan/image.hpp"

namespace augplan::complete {

struct ScaleCalibration {
  std::string fitted_on;     // which frames it was fitted on (free text)
  std::vector<double> b;     // bin centres of the raw b (m), strictly increasing, > 0
  std::vector<double> scale; // factor at each centre, > 0; same length as b

  /// The factor for a raw b: scale[0] below b[0], scale.back() above b.back(), linear in
  /// log(b) between neighbouring centres.
  double factor(double raw_b) const;
  /// b <- b * factor(b) for every pixel.
  void apply(Image<float>& b_image) const;
};

}  // namespace augplan::complete
