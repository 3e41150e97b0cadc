// sparsify.gradient, sparsify.uniform, sparsify.range: rgb + depth in, sparse depth + metrics out.
#include "sparsify_stages.hpp"

#include <stdexcept>
#include <string>

#include "augplan/messages.hpp"
#include "gradient_sparsifier.hpp"
#include "range_sparsifier.hpp"
#include "uniform_sparsifier.hpp"

namespace augplan::sparsify {
namespace {

void check_range(const Params& p) {
  if (!(p.real("z_max") > p.real("z_min"))) throw ParamError("z_max", "must be greater than z_min");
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

void emit(Io& io, std::shared_ptr<DepthImage> depth, std::shared_ptr<Metrics> metrics) {
  io.emit("depth", std::shared_ptr<const DepthImage>(std::move(depth)));
  io.emit("metrics", std::shared_ptr<const Metrics>(std::move(metrics)));
}

GradientSparsifyParams gradient_params(const Params& p) {
  GradientSparsifyParams g;
  g.phi = p.real("phi");
  g.blur_sigma = p.real("blur_sigma");
  g.blur_kernel = static_cast<int>(p.integer("blur_kernel"));
  g.dilate = p.boolean("dilate");
  g.dilation_kernel = static_cast<int>(p.integer("dilation_kernel"));
  g.z_min = p.real("z_min");
  g.z_max = p.real("z_max");
  g.validate();
  return g;
}

class Gradient final : public Stage {
 public:
  explicit Gradient(StageContext& ctx) : params_(gradient_params(ctx.params())), seed_(ctx.seed()) {}
  void process(Io& io) override {
    auto rgb = io.input<RgbImage>("rgb");
    auto depth = io.input<DepthImage>("depth");
    if (!rgb || !depth) return;
    GradientSparsifyResult r = gradient_sparsify(rgb->image, depth->depth, params_, seed_);
    auto m = io.make<Metrics>();
    m->set("mask_fraction", r.mask_fraction)
        .set("dilated_fraction", r.dilated_fraction)
        .set("kept_fraction", r.kept_fraction)
        .set("kept_of_valid", r.kept_of_valid)
        .set("threshold", r.threshold);
    emit(io, like(io, *depth, std::move(r.depth)), m);
  }

 private:
  GradientSparsifyParams params_;
  std::uint64_t seed_;
};

class Uniform final : public Stage {
 public:
  explicit Uniform(StageContext& ctx)
      : ctx_(ctx), samples_(static_cast<std::size_t>(ctx.params().integer("samples"))),
        z_min_(ctx.params().real("z_min")), z_max_(ctx.params().real("z_max")) {}
  void process(Io& io) override {
    auto depth = io.input<DepthImage>("depth");
    if (!depth) return;
    UniformSparsifyResult r = uniform_sparsify(depth->depth, samples_, z_min_, z_max_, ctx_.rng());
    const double n = static_cast<double>(depth->depth.size());
    auto m = io.make<Metrics>();
    m->set("samples", static_cast<double>(r.samples))
        .set("candidates", static_cast<double>(r.candidates))
        .set("kept_fraction", n > 0 ? r.samples / n : 0.0);
    emit(io, like(io, *depth, std::move(r.depth)), m);
  }

 private:
  StageContext& ctx_;
  std::size_t samples_;
  double z_min_, z_max_;
};

class Range final : public Stage {
 public:
  explicit Range(StageContext& ctx) : z_min_(ctx.params().real("z_min")), z_max_(ctx.params().real("z_max")) {}
  void process(Io& io) override {
    auto depth = io.input<DepthImage>("depth");
    if (!depth) return;
    RangeCutResult r = range_cut(depth->depth, z_min_, z_max_);
    const double n = static_cast<double>(depth->depth.size());
    auto m = io.make<Metrics>();
    m->set("kept_fraction", n > 0 ? r.kept / n : 0.0)
        .set("kept_of_valid", r.valid_in ? static_cast<double>(r.kept) / r.valid_in : 0.0);
    emit(io, like(io, *depth, std::move(r.depth)), m);
  }

 private:
  double z_min_, z_max_;
};

}  // namespace

StageSpec gradient_spec() {
  const GradientSparsifyParams d;
  return StageSpec::of<Gradient>(
             "sparsify.gradient",
             "Keeps depth only where the image gradient is large (Fehr, Taubner et al., Sec. Depth "
             "Map Augmentation): Gaussian blur of the grey image, Sobel gradient magnitude, the "
             "round(phi N) pixels of largest magnitude (ties broken by a seeded hash), 3x3 dilation "
             "of that mask, then a hard cut at z_max. phi counts all image pixels before dilation; "
             "metrics report the fractions before (mask_fraction) and after (dilated_fraction) "
             "dilation and of the output (kept_fraction).")
      .input<RgbImage>("rgb", "colour image (BGR); resized to the depth size when it differs")
      .input<DepthImage>("depth", "dense z-depth (m, 0 = invalid)")
      .output<DepthImage>("depth", "sparse z-depth (m, 0 = dropped)")
      .output<Metrics>("metrics", "mask_fraction, dilated_fraction, kept_fraction, kept_of_valid, threshold")
      .param(ParamSpec::real("phi", d.phi).range(0, 1).describe(
          "fraction of all image pixels kept by the gradient threshold, before dilation (paper: 0.25)"))
      .param(ParamSpec::real("blur_sigma", d.blur_sigma).range(0, 20).in("px").describe(
          "sigma of the Gaussian blur before the Sobel (0 with blur_kernel 0: no blur)"))
      .param(ParamSpec::integer("blur_kernel", d.blur_kernel).range(0, 31).in("px").describe(
          "odd blur kernel size; 0 = 2 ceil(3 sigma) + 1"))
      .param(ParamSpec::boolean("dilate", d.dilate).describe("dilate the gradient mask (paper: 3x3)"))
      .param(ParamSpec::integer("dilation_kernel", d.dilation_kernel).range(1, 15).in("px").describe(
          "odd size of the square dilation kernel"))
      .param(ParamSpec::real("z_min", d.z_min).at_least(0).in("m").describe("drop depth below this"))
      .param(ParamSpec::real("z_max", d.z_max).at_least(0).in("m").describe(
          "hard cut: drop depth above this (paper: 6 m)"))
      .checked_by([](const Params& p, PortTypes&) { gradient_params(p); });
}

StageSpec uniform_spec() {
  return StageSpec::of<Uniform>(
             "sparsify.uniform",
             "Keeps `samples` depth pixels drawn uniformly without replacement among the valid "
             "pixels in [z_min, z_max] (Ma & Karaman 2018 use 200 and 500), from the stage's "
             "seeded generator.")
      .optional_input<RgbImage>("rgb", "colour image (unused; accepted so sparsifiers are interchangeable)")
      .input<DepthImage>("depth", "dense z-depth (m, 0 = invalid)")
      .output<DepthImage>("depth", "sparse z-depth (m, 0 = not sampled)")
      .output<Metrics>("metrics", "samples, candidates, kept_fraction")
      .param(ParamSpec::integer("samples", 200).at_least(0).describe("number of pixels to keep"))
      .param(ParamSpec::real("z_min", 0.0).at_least(0).in("m").describe("sample only depth >= z_min"))
      .param(ParamSpec::real("z_max", 1e6).at_least(0).in("m").describe("sample only depth <= z_max"))
      .checked_by([](const Params& p, PortTypes&) { check_range(p); });
}

StageSpec range_spec() {
  return StageSpec::of<Range>(
             "sparsify.range",
             "Plain range cut: keeps valid depth in [z_min, z_max] (the paper's \"raw (< 10 m)\").")
      .optional_input<RgbImage>("rgb", "colour image (unused; accepted so sparsifiers are interchangeable)")
      .input<DepthImage>("depth", "z-depth (m, 0 = invalid)")
      .output<DepthImage>("depth", "z-depth (m) with pixels outside the range set to 0")
      .output<Metrics>("metrics", "kept_fraction, kept_of_valid")
      .param(ParamSpec::real("z_min", 0.0).at_least(0).in("m").describe("drop depth below this"))
      .param(ParamSpec::real("z_max", 10.0).at_least(0).in("m").describe("drop depth above this"))
      .checked_by([](const Params& p, PortTypes&) { check_range(p); });
}

}  // namespace augplan::sparsify
