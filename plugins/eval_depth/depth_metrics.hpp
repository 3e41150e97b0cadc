// Depth-completion error metrics (Eigen et al. 2014 / Ma & Karaman 2018 conventions):
// RMSE, MAE, REL = mean |d - d*| / d*, delta_k = fraction with max(d/d*, d*/d) < 1.25^k,
// plus calibration of a Laplace uncertainty b: binned mean |e| vs mean b (E|e| = b for a
// Laplace) and the NLL = log(2b) + |e|/b; the expected calibration error of the bins (ECE) and
// of the Laplace central intervals |e| <= b ln(1/(1-p)) (Kuleshov et al. 2018).
//
// Pixel sets: ground truth d* valid (> 0, finite). A pixel whose prediction is invalid is a
// "miss": it counts in missing_fraction and is left out of every error.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "augplan/image.hpp"

namespace augplan {
struct Metrics;
}

namespace augplan::eval_depth {

/// Sums over pixels with both a valid prediction and valid truth (plus the misses).
struct ErrorSums {
  std::int64_t gt = 0;       // valid ground-truth pixels
  std::int64_t missing = 0;  // of which the prediction is invalid
  std::int64_t n = 0;        // pixels with both
  double sq = 0, abs = 0, rel = 0;
  double signed_sum = 0;        // sum of d - d* (m): > 0 = placed too far
  std::int64_t too_far = 0;     // pixels with d - d* > kTooFar
  std::int64_t too_near = 0;    // pixels with d* - d > kTooFar
  std::int64_t d1 = 0, d2 = 0, d3 = 0;
  /// A surface placed this much farther than it is (m): free space inside a 0.3 m robot radius
  /// where there is an obstacle, what a planner on the completed depth flies into.
  static constexpr double kTooFar = 0.1;

  void add(float pred, float truth);
  void merge(const ErrorSums& o);
  double rmse() const;
  double mae() const;
  double rel_mean() const;
  double bias() const;               // mean d - d* (m)
  double too_far_fraction() const;   // share of the pixels with d - d* > kTooFar
  double too_near_fraction() const;  // share of the pixels with d* - d > kTooFar
  double delta(int k) const;  // k = 1, 2, 3
  double missing_fraction() const;
  /// Writes prefix + {pixels, missing_fraction, rmse, mae, rel, delta1, delta2, delta3, bias,
  /// too_far_10cm, too_near_10cm} (errors NaN when n == 0).
  void write(Metrics& m, const std::string& prefix) const;
};

/// Calibration bins over b on a log scale between b_min and b_max (values outside go to the
/// end bins), so that bins are the same in every frame and can be summed over a run.
struct CalibrationSums {
  CalibrationSums() = default;
  CalibrationSums(int bins, double b_min, double b_max);
  int bins = 0;
  double b_min = 0.01, b_max = 2.0;
  std::vector<std::int64_t> count;
  std::vector<double> sum_abs, sum_b;
  std::int64_t n = 0;
  double nll = 0;
  /// within[j]: pixels with |e| <= b ln(1/(1-p_j)), p_j = kIntervalLevels[j] (for a Laplace,
  /// a fraction p_j of the pixels).
  static constexpr std::array<double, 9> kIntervalLevels{0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9};
  std::array<std::int64_t, 9> within{};

  int bin_of(double b) const;
  void add(float abs_error, float b);
  void merge(const CalibrationSums& o);
  /// Count-weighted mean over bins of |mean|e| - mean b| (m): 0 for a calibrated model.
  /// Reported as both ece and mean_gap (its older name).
  double mean_gap() const;
  /// Max over bins holding >= 1 % of the pixels of mean|e| / mean b (1 when calibrated, > 1
  /// over-confident).
  double ratio_max() const;
  /// Mean over p of |fraction within the p interval - p| (0 when calibrated).
  double interval_ece() const;
  void write(Metrics& m, const std::string& prefix) const;
};

struct EvalOptions {
  double z_max = 6.0;   // m, split into near (truth <= z_max) and far (truth > z_max)
  bool unobserved = true;  // also report pixels not in the sparse input (when it is given)
  int bins = 10;
  double b_min = 0.01, b_max = 2.0;  // m, calibration bin range
};

/// Everything accumulated for one frame (or, merged, for a run).
struct FrameEval {
  ErrorSums all, near, far, unobserved, unobserved_near;
  /// With material labels: pixels whose true surface is textureless paint (all depths), and
  /// those of them that are unobserved and near - where the gradient sparsifier leaves the
  /// completion the least to go on.
  ErrorSums textureless, textureless_unobserved_near;
  bool has_sparse = false;
  bool has_scale = false;
  bool has_material = false;
  CalibrationSums calib, calib_unobserved, calib_textureless;
  void merge(const FrameEval& o);
  /// Writes every set; `unobserved.*` only with a sparse input, `calib.*` only with a scale,
  /// `textureless.*` (and `calib_textureless.*` with a scale) only with material labels.
  void write(Metrics& m, const std::string& prefix) const;
};

/// Throws std::invalid_argument when sizes differ. `sparse`, `scale` and `material` may be
/// null; `material` holds augplan::Material values per pixel (sim.rgbd_camera's labels).
FrameEval evaluate_frame(const Image<float>& pred, const Image<float>& truth, const Image<float>* sparse,
                         const Image<float>* scale, const EvalOptions& opt,
                         const Image<std::uint16_t>* material = nullptr);

}  // namespace augplan::eval_depth
