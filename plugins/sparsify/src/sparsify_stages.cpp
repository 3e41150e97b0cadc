// sparsify.gradient, sparsify.uniform, sparsify.range: rgb + depth in, sparse depth + metrics out.
#include "sparsify_stages.hpp"

#include <stdexcept>
#include <string>

#include "augplan/messages.hpp"
#include "augplan/param_set.hpp"
#include "augplan/ports.hpp"
#include "augplan/sparsify/gradient_sparsifier.hpp"
#include "augplan/sparsify/range_sparsifier.hpp"
#include "augplan/sparsify/uniform_sparsifier.hpp"

namespace augplan::sparsify {
namespace {

// Ports shared by the three sparsifiers, so that they stay interchangeable.
constexpr Input<RgbImage> kRgb{"rgb"};
constexpr Input<DepthImage> kDepthIn{"depth"};
constexpr Output<DepthImage> kDepthOut{"depth"};
constexpr Output<Metrics> kMetrics{"metrics"};

/// A depth range [z_min, z_max] (m), the option struct of sparsify.uniform's and .range's limits.
struct UniformParams {
  std::int64_t samples = 200;
  double z_min = 0.0;
  double z_max = 1e6;
  void validate() const {
    if (!(z_max > z_min)) throw ParamError("z_max", "must be greater than z_min");
  }
};

struct RangeParams {
  double z_min = 0.0;
  double z_max = 10.0;
  void validate() const {
    if (!(z_max > z_min)) throw ParamError("z_max", "must be greater than z_min");
  }
};

const ParamSet<GradientSparsifyParams>& gradient_params() {
  using P = GradientSparsifyParams;
  static const ParamSet<P> set = ParamSet<P>()
      .bind("phi", &P::phi).range(0, 1)
      .describe("fraction of all image pixels kept by the gradient threshold, before dilation (paper: 0.25)")
      .bind("blur_sigma", &P::blur_sigma).range(0, 20).in("px")
      .describe("sigma of the Gaussian blur before the Sobel (0 with blur_kernel 0: no blur)")
      .bind("blur_kernel", &P::blur_kernel).range(0, 31).in("px").describe("odd blur kernel size; 0 = 2 ceil(3 sigma) + 1")
      .bind("dilate", &P::dilate).describe("dilate the gradient mask (paper: 3x3)")
      .bind("dilation_kernel", &P::dilation_kernel).range(1, 15).in("px").describe("odd size of the square dilation kernel")
      .bind("z_min", &P::z_min).at_least(0).in("m").describe("drop depth below this")
      .bind("z_max", &P::z_max).at_least(0).in("m").describe("hard cut: drop depth above this (paper: 6 m)");
  return set;
}

const ParamSet<UniformParams>& uniform_params() {
  using P = UniformParams;
  static const ParamSet<P> set = ParamSet<P>()
      .bind("samples", &P::samples).at_least(0).describe("number of pixels to keep")
      .bind("z_min", &P::z_min).at_least(0).in("m").describe("sample only depth >= z_min")
      .bind("z_max", &P::z_max).at_least(0).in("m").describe("sample only depth <= z_max");
  return set;
}

const ParamSet<RangeParams>& range_params() {
  using P = RangeParams;
  static const ParamSet<P> set = ParamSet<P>()
      .bind("z_min", &P::z_min).at_least(0).in("m").describe("drop depth below this")
      .bind("z_max", &P::z_max).at_least(0).in("m").describe("drop depth above this");
  return set;
}

/// The spec's ports, parameters and check hook (the ParamSet's read() runs validate()).
template <typename P>
StageSpec& with(StageSpec& spec, const ParamSet<P>& params, std::string depth_doc, std::string metrics_doc) {
  spec.outputs.push_back(kDepthOut.declare(std::move(depth_doc)));
  spec.outputs.push_back(kMetrics.declare(std::move(metrics_doc)));
  return add_params(spec, params);
}

std::shared_ptr<DepthImage> like(Io& io, const DepthImage& in, Image<float> depth) {
  auto out = io.make<DepthImage>();
  out->stamp = in.stamp;
  out->frame_id = in.frame_id;
  out->depth = std::move(depth);
  // Kept pixels keep their confidence (e.g. a completion's Laplace scale after a range cut);
  // dropped ones are invalid depth, so their confidence means nothing.
  if (in.confidence && in.confidence->width() == out->depth.width() && in.confidence->height() == out->depth.height()) {
    out->confidence = in.confidence;
    out->confidence_kind = in.confidence_kind;
  }
  return out;
}

class Gradient final : public Stage {
 public:
  explicit Gradient(StageContext& ctx) : params_(gradient_params().read(ctx.params())), seed_(ctx.seed()) {}
  void process(Io& io) override {
    auto rgb = kRgb(io);
    auto depth = kDepthIn(io);
    if (!rgb || !depth) return;
    GradientSparsifyResult r = gradient_sparsify(rgb->image, depth->depth, params_, seed_);
    auto m = io.make<Metrics>();
    m->set("mask_fraction", r.mask_fraction)
        .set("dilated_fraction", r.dilated_fraction)
        .set("kept_fraction", r.kept_fraction)
        .set("kept_of_valid", r.kept_of_valid)
        .set("threshold", r.threshold);
    kDepthOut.emit(io, like(io, *depth, std::move(r.depth)));
    kMetrics.emit(io, m);
  }

 private:
  GradientSparsifyParams params_;
  std::uint64_t seed_;
};

class Uniform final : public Stage {
 public:
  explicit Uniform(StageContext& ctx) : ctx_(ctx), params_(uniform_params().read(ctx.params())) {}
  void process(Io& io) override {
    auto depth = kDepthIn(io);
    if (!depth) return;
    UniformSparsifyResult r = uniform_sparsify(depth->depth, static_cast<std::size_t>(params_.samples),
                                               params_.z_min, params_.z_max, ctx_.rng());
    const double n = static_cast<double>(depth->depth.size());
    auto m = io.make<Metrics>();
    m->set("samples", static_cast<double>(r.samples))
        .set("candidates", static_cast<double>(r.candidates))
        .set("kept_fraction", n > 0 ? r.samples / n : 0.0);
    kDepthOut.emit(io, like(io, *depth, std::move(r.depth)));
    kMetrics.emit(io, m);
  }

 private:
  StageContext& ctx_;
  UniformParams params_;
};

class Range final : public Stage {
 public:
  explicit Range(StageContext& ctx) : params_(range_params().read(ctx.params())) {}
  void process(Io& io) override {
    auto depth = kDepthIn(io);
    if (!depth) return;
    RangeCutResult r = range_cut(depth->depth, params_.z_min, params_.z_max);
    const double n = static_cast<double>(depth->depth.size());
    auto m = io.make<Metrics>();
    m->set("kept_fraction", n > 0 ? r.kept / n : 0.0)
        .set("kept_of_valid", r.valid_in ? static_cast<double>(r.kept) / r.valid_in : 0.0);
    kDepthOut.emit(io, like(io, *depth, std::move(r.depth)));
    kMetrics.emit(io, m);
  }

 private:
  RangeParams params_;
};

}  // namespace

StageSpec gradient_spec() {
  StageSpec s = StageSpec::of<Gradient>(
      "sparsify.gradient",
      "Keeps depth only where the image gradient is large (Fehr, Taubner et al., Sec. Depth "
      "Map Augmentation): Gaussian blur of the grey image, Sobel gradient magnitude, the "
      "round(phi N) pixels of largest magnitude (ties broken by a seeded hash), 3x3 dilation "
      "of that mask, then a hard cut at z_max. phi counts all image pixels before dilation; "
      "metrics report the fractions before (mask_fraction) and after (dilated_fraction) "
      "dilation and of the output (kept_fraction).");
  s.inputs = {kRgb.declare("colour image (BGR); resized to the depth size when it differs"),
              kDepthIn.declare("dense z-depth (m, 0 = invalid)")};
  return with(s, gradient_params(), "sparse z-depth (m, 0 = dropped)", "mask_fraction, dilated_fraction, kept_fraction, kept_of_valid, threshold");
}

StageSpec uniform_spec() {
  StageSpec s = StageSpec::of<Uniform>(
      "sparsify.uniform",
      "Keeps `samples` depth pixels drawn uniformly without replacement among the valid "
      "pixels in [z_min, z_max] (Ma & Karaman 2018 use 200 and 500), from the stage's "
      "seeded generator.");
  s.inputs = {kRgb.optional("colour image (unused; accepted so sparsifiers are interchangeable)"),
              kDepthIn.declare("dense z-depth (m, 0 = invalid)")};
  return with(s, uniform_params(), "sparse z-depth (m, 0 = not sampled)", "samples, candidates, kept_fraction");
}

StageSpec range_spec() {
  StageSpec s = StageSpec::of<Range>(
      "sparsify.range", "Plain range cut: keeps valid depth in [z_min, z_max] (the paper's \"raw (< 10 m)\").");
  s.inputs = {kRgb.optional("colour image (unused; accepted so sparsifiers are interchangeable)"),
              kDepthIn.declare("z-depth (m, 0 = invalid)")};
  return with(s, range_params(), "z-depth (m) with pixels outside the range set to 0", "kept_fraction, kept_of_valid");
}

}  // namespace augplan::sparsify
