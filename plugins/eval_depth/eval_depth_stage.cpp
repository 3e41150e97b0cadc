// eval.depth — per-frame depth errors and uncertainty calibration, run aggregates at finish().
#include <cmath>
#include <map>

#include "augplan/messages.hpp"
#include "augplan/param_set.hpp"
#include "augplan/ports.hpp"
#include "depth_metrics.hpp"
#include "eval_depth_stage.hpp"

namespace augplan::eval_depth {
namespace {

constexpr Input<DepthImage> kPrediction{"prediction"};
constexpr Input<DepthImage> kTruth{"truth"};
constexpr Input<DepthImage> kSparse{"sparse"};
constexpr Input<LabelImage> kMaterial{"material"};
constexpr Output<Metrics> kMetrics{"metrics"};

/// The metric options (their defaults are EvalOptions') plus the stage's own switch.
struct DepthEvalParams : EvalOptions {
  bool use_confidence = true;
  void validate() const {
    if (!(b_max > b_min)) throw ParamError("scale_max", "must be greater than scale_min");
  }
};

const ParamSet<DepthEvalParams>& depth_eval_params() {
  using P = DepthEvalParams;
  static const ParamSet<P> set = ParamSet<P>()
      .bind("z_max", &P::z_max).at_least(0).in("m").describe("near/far split on the true depth")
      .bind("unobserved", &P::unobserved)
      .describe("also report pixels not in the sparse input (needs the sparse port)")
      .bind("use_confidence", &P::use_confidence).describe("evaluate a laplace_scale confidence when present")
      .bind("bins", &P::bins).range(1, 100).describe("calibration bins (log-spaced in b)")
      .bind("scale_min", &P::b_min).at_least(1e-6).in("m").describe("lower edge of the calibration bins")
      .bind("scale_max", &P::b_max).at_least(1e-6).in("m").describe("upper edge of the calibration bins");
  return set;
}

class DepthEval final : public Stage {
 public:
  explicit DepthEval(StageContext& ctx)
      : ctx_(ctx), params_(depth_eval_params().read(ctx.params())) {}

  void process(Io& io) override {
    auto pred = kPrediction(io);
    auto truth = kTruth(io);
    if (!pred || !truth) return;
    auto sparse = kSparse(io);
    const Image<float>* scale = nullptr;
    if (params_.use_confidence && pred->confidence && pred->confidence_kind == "laplace_scale") scale = &*pred->confidence;
    auto material = kMaterial(io);
    if (material && material->meaning != "material")
      throw std::invalid_argument("eval.depth: input 'material' holds labels meaning '" + material->meaning +
                                  "' (expected 'material', sim.rgbd_camera's material output)");
    const FrameEval f = evaluate_frame(pred->depth, truth->depth, sparse ? &sparse->depth : nullptr, scale, params_,
                                       material ? &material->labels : nullptr);
    run_.merge(f);
    auto m = io.make<Metrics>();
    f.write(*m, "");
    ++frames_;
    for (const auto& [k, v] : m->values) {
      if (!std::isfinite(v)) continue;
      auto [it, fresh] = frame_sums_.try_emplace(k, std::pair<double, std::int64_t>{0.0, 0});
      if (fresh) order_.push_back(k);
      it->second.first += v;
      ++it->second.second;
    }
    kMetrics.emit(io, std::move(m));
  }

  void finish() override {
    if (frames_ == 0) return;
    Metrics m;
    m.label("aggregation", "pixel.*: errors over all pixels of the run; frame_mean.*: mean of per-frame values");
    m.set("frames", static_cast<double>(frames_));
    run_.write(m, "pixel.");
    for (const auto& k : order_) {
      const auto& [sum, n] = frame_sums_.at(k);
      m.set("frame_mean." + k, sum / static_cast<double>(n));
    }
    ctx_.report(m);
  }

 private:
  StageContext& ctx_;
  DepthEvalParams params_;
  FrameEval run_;
  std::int64_t frames_ = 0;
  std::map<std::string, std::pair<double, std::int64_t>> frame_sums_;
  std::vector<std::string> order_;
};

}  // namespace

StageSpec depth_eval_spec() {
  StageSpec s = StageSpec::of<DepthEval>(
      "eval.depth",
      "Per-frame depth errors on valid ground-truth pixels: rmse, mae, rel, delta1-3, bias (mean "
      "prediction - truth, m; > 0 = too far) and too_far_10cm / too_near_10cm (share placed > 0.1 m too far / too near) over "
      "pixels with both a prediction and truth, missing_fraction = truth pixels without a "
      "prediction; the same for near (truth <= z_max), far (> z_max) and, with a sparse input, "
      "unobserved pixels (not in the sparse input). With a 'laplace_scale' confidence: binned "
      "mean |error| vs mean b and the Laplace NLL (calib.*), calib.ece = count-weighted mean over "
      "bins of |mean|e| - mean b| (m; also mean_gap), calib.ratio_max = max of mean|e| / mean b "
      "over bins with >= 1 % of the pixels, calib.interval_ece = mean over p = 0.1..0.9 of "
      "|fraction with |e| <= b ln(1/(1-p)) - p| (Laplace central intervals); the same as "
      "calib_unobserved.* on unobserved pixels. With material labels: textureless.* on pixels whose true "
      "surface is textureless paint, textureless_unobserved_near.* on those of them that are unobserved and "
      "near, calib_textureless.* (with a scale). At the end of the run: pixel.* "
      "(pixel-weighted over the run) and frame_mean.* (mean of the per-frame values).");
  s.inputs = {kPrediction.declare("predicted z-depth (m, 0 = no prediction)"),
              kTruth.declare("ground-truth z-depth (m, 0 = unknown)"),
              kSparse.optional("the sparse input of the completion (for the unobserved split)"),
              kMaterial.optional("augplan::Material per pixel of the truth (for the textureless split)")};
  s.outputs = {kMetrics.declare("per-frame metrics")};
  add_params(s, depth_eval_params());
  return s;
}

}  // namespace augplan::eval_depth
