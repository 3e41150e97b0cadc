#include "depth_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "augplan/messages.hpp"
#include "augplan/world_model.hpp"

namespace augplan::eval_depth {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
bool valid(float z) { return z > 0.0f && std::isfinite(z); }
}  // namespace

void ErrorSums::add(float pred, float truth) {
  ++gt;
  if (!valid(pred)) {
    ++missing;
    return;
  }
  ++n;
  const double e = static_cast<double>(pred) - truth;
  sq += e * e;
  abs += std::abs(e);
  rel += std::abs(e) / truth;
  signed_sum += e;
  too_far += e > kTooFar;
  too_near += e < -kTooFar;
  const double ratio = std::max(static_cast<double>(pred) / truth, static_cast<double>(truth) / pred);
  d1 += ratio < 1.25;
  d2 += ratio < 1.25 * 1.25;
  d3 += ratio < 1.25 * 1.25 * 1.25;
}

void ErrorSums::merge(const ErrorSums& o) {
  gt += o.gt;
  missing += o.missing;
  n += o.n;
  sq += o.sq;
  abs += o.abs;
  rel += o.rel;
  signed_sum += o.signed_sum;
  too_far += o.too_far;
  too_near += o.too_near;
  d1 += o.d1;
  d2 += o.d2;
  d3 += o.d3;
}

double ErrorSums::rmse() const { return n ? std::sqrt(sq / n) : kNaN; }
double ErrorSums::mae() const { return n ? abs / n : kNaN; }
double ErrorSums::rel_mean() const { return n ? rel / n : kNaN; }
double ErrorSums::bias() const { return n ? signed_sum / n : kNaN; }
double ErrorSums::too_far_fraction() const { return n ? static_cast<double>(too_far) / n : kNaN; }
double ErrorSums::too_near_fraction() const { return n ? static_cast<double>(too_near) / n : kNaN; }
double ErrorSums::delta(int k) const {
  if (!n) return kNaN;
  return static_cast<double>(k == 1 ? d1 : k == 2 ? d2 : d3) / n;
}
double ErrorSums::missing_fraction() const { return gt ? static_cast<double>(missing) / gt : kNaN; }

void ErrorSums::write(Metrics& m, const std::string& p) const {
  m.set(p + "pixels", static_cast<double>(n))
      .set(p + "missing_fraction", missing_fraction())
      .set(p + "rmse", rmse())
      .set(p + "mae", mae())
      .set(p + "rel", rel_mean())
      .set(p + "delta1", delta(1))
      .set(p + "delta2", delta(2))
      .set(p + "delta3", delta(3))
      .set(p + "bias", bias())
      .set(p + "too_far_10cm", too_far_fraction())
      .set(p + "too_near_10cm", too_near_fraction());
}

CalibrationSums::CalibrationSums(int bins_, double lo, double hi)
    : bins(bins_), b_min(lo), b_max(hi), count(bins_, 0), sum_abs(bins_, 0.0), sum_b(bins_, 0.0) {}

int CalibrationSums::bin_of(double b) const {
  if (bins <= 1) return 0;
  const double t = (std::log(std::max(b, 1e-12)) - std::log(b_min)) / (std::log(b_max) - std::log(b_min));
  return std::clamp(static_cast<int>(std::floor(t * bins)), 0, bins - 1);
}

void CalibrationSums::add(float abs_error, float b) {
  if (!(b > 0.0f) || !std::isfinite(b)) return;
  const int k = bin_of(b);
  ++count[k];
  sum_abs[k] += abs_error;
  sum_b[k] += b;
  ++n;
  nll += std::log(2.0 * b) + abs_error / b;
  // |e| <= b ln(1/(1-p)) <=> 1 - exp(-|e|/b) <= p: the Laplace CDF of |e|, computed once.
  const double u = 1.0 - std::exp(-static_cast<double>(abs_error) / b);
  for (std::size_t j = 0; j < within.size(); ++j) within[j] += u <= kIntervalLevels[j];
}

void CalibrationSums::merge(const CalibrationSums& o) {
  if (count.empty()) *this = CalibrationSums(o.bins, o.b_min, o.b_max);
  for (int k = 0; k < bins && k < o.bins; ++k) {
    count[k] += o.count[k];
    sum_abs[k] += o.sum_abs[k];
    sum_b[k] += o.sum_b[k];
  }
  n += o.n;
  nll += o.nll;
  for (std::size_t j = 0; j < within.size(); ++j) within[j] += o.within[j];
}

double CalibrationSums::mean_gap() const {
  if (!n) return kNaN;
  double g = 0;
  for (int k = 0; k < bins; ++k)
    if (count[k]) g += std::abs(sum_abs[k] - sum_b[k]);  // = count * |mean|e| - mean b|
  return g / n;
}

double CalibrationSums::ratio_max() const {
  double r = kNaN;
  for (int k = 0; k < bins; ++k)
    if (count[k] > 0 && count[k] * 100 >= n && sum_b[k] > 0) {
      const double q = sum_abs[k] / sum_b[k];  // = mean|e| / mean b
      if (!(q <= r)) r = q;                    // also replaces the initial NaN
    }
  return r;
}

double CalibrationSums::interval_ece() const {
  if (!n) return kNaN;
  double g = 0;
  for (std::size_t j = 0; j < within.size(); ++j)
    g += std::abs(static_cast<double>(within[j]) / n - kIntervalLevels[j]);
  return g / within.size();
}

void CalibrationSums::write(Metrics& m, const std::string& p) const {
  m.set(p + "pixels", static_cast<double>(n))
      .set(p + "nll", n ? nll / n : kNaN)
      .set(p + "mean_gap", mean_gap())
      .set(p + "ece", mean_gap())
      .set(p + "ratio_max", ratio_max())
      .set(p + "interval_ece", interval_ece());
  for (int k = 0; k < bins; ++k) {
    const std::string b = p + "bin" + std::to_string(k) + ".";
    m.set(b + "count", static_cast<double>(count[k]))
        .set(b + "mean_abs_error", count[k] ? sum_abs[k] / count[k] : kNaN)
        .set(b + "mean_scale", count[k] ? sum_b[k] / count[k] : kNaN);
  }
}

void FrameEval::merge(const FrameEval& o) {
  all.merge(o.all);
  near.merge(o.near);
  far.merge(o.far);
  unobserved.merge(o.unobserved);
  unobserved_near.merge(o.unobserved_near);
  textureless.merge(o.textureless);
  textureless_unobserved_near.merge(o.textureless_unobserved_near);
  has_sparse = has_sparse || o.has_sparse;
  has_scale = has_scale || o.has_scale;
  has_material = has_material || o.has_material;
  if (o.has_scale) {
    calib.merge(o.calib);
    calib_unobserved.merge(o.calib_unobserved);
    if (o.has_material) calib_textureless.merge(o.calib_textureless);
  }
}

void FrameEval::write(Metrics& m, const std::string& p) const {
  all.write(m, p);
  near.write(m, p + "near.");
  far.write(m, p + "far.");
  if (has_sparse) {
    unobserved.write(m, p + "unobserved.");
    unobserved_near.write(m, p + "unobserved_near.");
  }
  if (has_material) {
    textureless.write(m, p + "textureless.");
    if (has_sparse) textureless_unobserved_near.write(m, p + "textureless_unobserved_near.");
  }
  if (has_scale) {
    calib.write(m, p + "calib.");
    if (has_sparse) calib_unobserved.write(m, p + "calib_unobserved.");
    if (has_material) calib_textureless.write(m, p + "calib_textureless.");
  }
}

FrameEval evaluate_frame(const Image<float>& pred, const Image<float>& truth, const Image<float>* sparse,
                         const Image<float>* scale, const EvalOptions& opt,
                         const Image<std::uint16_t>* material) {
  auto size = [](const Image<float>& i) { return std::to_string(i.width()) + "x" + std::to_string(i.height()); };
  if (!pred.same_size(truth))
    throw std::invalid_argument("eval.depth: prediction is " + size(pred) + ", truth is " + size(truth));
  if (sparse && !sparse->same_size(truth))
    throw std::invalid_argument("eval.depth: sparse is " + size(*sparse) + ", truth is " + size(truth));
  if (scale && !scale->same_size(truth))
    throw std::invalid_argument("eval.depth: prediction confidence is " + size(*scale) + ", truth is " + size(truth));
  if (material && !(material->width() == truth.width() && material->height() == truth.height()))
    throw std::invalid_argument("eval.depth: material is " + std::to_string(material->width()) + "x" +
                                std::to_string(material->height()) + ", truth is " + size(truth));
  FrameEval f;
  f.has_material = material != nullptr;
  f.has_sparse = sparse && opt.unobserved;
  f.has_scale = scale != nullptr;
  if (f.has_scale) {
    f.calib = CalibrationSums(opt.bins, opt.b_min, opt.b_max);
    f.calib_unobserved = CalibrationSums(opt.bins, opt.b_min, opt.b_max);
    if (f.has_material) f.calib_textureless = CalibrationSums(opt.bins, opt.b_min, opt.b_max);
  }
  const auto zmax = static_cast<float>(opt.z_max);
  const float* P = pred.data();
  const float* T = truth.data();
  const float* S = sparse ? sparse->data() : nullptr;
  const float* B = scale ? scale->data() : nullptr;
  const std::uint16_t* M = material ? material->data() : nullptr;
  constexpr auto kTextureless = static_cast<std::uint16_t>(Material::Textureless);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const float t = T[i];
    if (!valid(t)) continue;
    const float p = P[i];
    f.all.add(p, t);
    (t <= zmax ? f.near : f.far).add(p, t);
    const bool unobs = f.has_sparse && !valid(S[i]);
    if (unobs) {
      f.unobserved.add(p, t);
      if (t <= zmax) f.unobserved_near.add(p, t);
    }
    const bool flat = M && M[i] == kTextureless;
    if (flat) {
      f.textureless.add(p, t);
      if (unobs && t <= zmax) f.textureless_unobserved_near.add(p, t);
    }
    if (B && valid(p)) {
      const float e = std::abs(p - t);
      f.calib.add(e, B[i]);
      if (unobs) f.calib_unobserved.add(e, B[i]);
      if (flat) f.calib_textureless.add(e, B[i]);
    }
  }
  return f;
}

}  // namespace augplan::eval_depth
