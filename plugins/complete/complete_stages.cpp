// complete.nearest, complete.ip_basic, complete.network: rgb + sparse depth in, dense depth
// (+ optional confidence) and metrics out.
#include "complete_stages.hpp"

#include <spdlog/logger.h>

#include <chrono>
#include <cmath>
#include <filesystem>

#include "augplan/messages.hpp"
#include "augplan/resource_cache.hpp"
#include "ip_basic.hpp"
#include "nearest_fill.hpp"
#include "network_completer.hpp"

namespace augplan::complete {
namespace {

using Clock = std::chrono::steady_clock;

ParamSpec report_ms_param() {
  return ParamSpec::boolean("report_ms", true)
      .describe("add the wall-clock time (ms) to the metrics (off: metrics files are byte-identical between runs)");
}

// Shared output step: metrics with fill statistics (and the time when asked); `non_finite`
// (network only): the fraction of the model's depth output that was NaN/inf.
void emit_result(Io& io, const DepthImage& sparse, Image<float> dense, std::optional<Image<float>> scale,
                 Clock::time_point t0, bool report_ms, std::optional<double> non_finite = std::nullopt) {
  const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  std::size_t measured = 0, filled = 0;
  const float* s = sparse.depth.data();
  const float* d = dense.data();
  for (std::size_t i = 0; i < dense.size(); ++i) {
    measured += s[i] > 0.0f && std::isfinite(s[i]);
    filled += d[i] > 0.0f && std::isfinite(d[i]);
  }
  const double n = dense.size() ? static_cast<double>(dense.size()) : 1.0;
  auto out = io.make<DepthImage>();
  out->stamp = sparse.stamp;
  out->frame_id = sparse.frame_id;
  out->depth = std::move(dense);
  if (scale) {
    out->confidence = std::move(scale);
    out->confidence_kind = "laplace_scale";
  }
  auto m = io.make<Metrics>();
  if (report_ms) m->set("ms", ms);
  m->set("measured_fraction", measured / n).set("filled_fraction", filled / n).set("empty_input", measured == 0 ? 1.0 : 0.0);
  if (non_finite) m->set("non_finite_fraction", *non_finite);
  io.emit("depth", std::shared_ptr<const DepthImage>(std::move(out)));
  io.emit("metrics", std::shared_ptr<const Metrics>(std::move(m)));
}

class Nearest final : public Stage {
 public:
  explicit Nearest(StageContext& ctx) : report_ms_(ctx.params().boolean("report_ms")) {}
  void process(Io& io) override {
    auto sparse = io.input<DepthImage>("depth");
    if (!sparse) return;
    const auto t0 = Clock::now();
    NearestFillResult r = nearest_fill(sparse->depth);
    emit_result(io, *sparse, std::move(r.depth), std::nullopt, t0, report_ms_);
  }

 private:
  bool report_ms_;
};

IpBasicParams ip_params(const Params& p) {
  IpBasicParams q;
  q.max_depth = p.real("max_depth");
  q.diamond_kernel = static_cast<int>(p.integer("diamond_kernel"));
  q.close_kernel = static_cast<int>(p.integer("close_kernel"));
  q.small_fill_kernel = static_cast<int>(p.integer("small_fill_kernel"));
  q.large_fill_kernel = static_cast<int>(p.integer("large_fill_kernel"));
  q.extend_top = p.boolean("extend_top");
  q.median_kernel = static_cast<int>(p.integer("median_kernel"));
  q.blur = p.str("blur");
  q.blur_kernel = static_cast<int>(p.integer("blur_kernel"));
  q.bilateral_sigma_depth = p.real("bilateral_sigma_depth");
  q.bilateral_sigma_space = p.real("bilateral_sigma_space");
  q.keep_measured = p.boolean("keep_measured");
  q.validate();
  return q;
}

class IpBasic final : public Stage {
 public:
  explicit IpBasic(StageContext& ctx) : params_(ip_params(ctx.params())), report_ms_(ctx.params().boolean("report_ms")) {}
  void process(Io& io) override {
    auto sparse = io.input<DepthImage>("depth");
    if (!sparse) return;
    const auto t0 = Clock::now();
    Image<float> dense = ip_basic_complete(sparse->depth, params_);
    emit_result(io, *sparse, std::move(dense), std::nullopt, t0, report_ms_);
  }

 private:
  IpBasicParams params_;
  bool report_ms_;
};

// Card + model from the stage params; errors are ParamErrors on `card` or `model`.
ModelCard network_card(const Params& p) {
  const std::filesystem::path model = p.str("model");
  const std::filesystem::path card = p.has("card") ? std::filesystem::path(p.str("card")) : default_card_path(model);
  ModelCard c;
  try {
    c = load_model_card(card, model);
  } catch (const CardError& e) {
    throw ParamError(p.has("card") ? "card" : "model", e.what());
  }
  const std::string& mismatch = p.str("on_size_mismatch");
  if (mismatch != "card") c.resize_on_mismatch = mismatch == "resize";
  return c;
}

// A network session for one stage at a time, from the process's pool: loading and the dry
// forward pass are paid once per process and model (validation, then every episode), not per
// run. A session's results do not depend on what it computed before.
std::shared_ptr<NetworkCompleter> load_network(const Params& p) {
  try {
    return ResourceCache::process().exclusive<NetworkCompleter>(
        "complete.network", resource_key(p), [&] { return std::make_shared<NetworkCompleter>(network_card(p)); });
  } catch (const ModelError& e) {
    throw ParamError("model", e.what());
  }
}

class Network final : public Stage {
 public:
  explicit Network(StageContext& ctx)
      : ctx_(ctx), net_(load_network(ctx.params())), keep_measured_(ctx.params().boolean("keep_measured")),
        report_ms_(ctx.params().boolean("report_ms")) {}
  void process(Io& io) override {
    auto rgb = io.input<RgbImage>("rgb");
    auto sparse = io.input<DepthImage>("depth");
    if (!rgb || !sparse) return;
    const auto t0 = Clock::now();
    NetworkOutput r = net_->run(rgb->image, sparse->depth, keep_measured_);
    const double non_finite = r.model_pixels ? static_cast<double>(r.non_finite) / r.model_pixels : 0.0;
    if (r.non_finite > 0 && !warned_) {  // once; the metrics carry it per frame
      ctx_.log().warn("model '{}' output NaN/inf depth at {} of {} pixels; those pixels are left invalid (0)",
                      net_->card().model_path.string(), r.non_finite, r.model_pixels);
      warned_ = true;
    }
    emit_result(io, *sparse, std::move(r.depth), std::move(r.scale), t0, report_ms_, non_finite);
  }

 private:
  StageContext& ctx_;
  std::shared_ptr<NetworkCompleter> net_;
  bool warned_ = false;
  bool keep_measured_;
  bool report_ms_;
};

}  // namespace

StageSpec nearest_spec() {
  return StageSpec::of<Nearest>(
             "complete.nearest",
             "Fills every pixel with the depth of its nearest valid pixel (exact Euclidean distance "
             "transform, Felzenszwalb & Huttenlocher 2012). Measured pixels are kept exactly. With no "
             "valid input pixel the output is all-invalid and metrics report empty_input = 1.")
      .optional_input<RgbImage>("rgb", "colour image (unused; accepted so completers are interchangeable)")
      .input<DepthImage>("depth", "sparse z-depth (m, 0 = invalid)")
      .output<DepthImage>("depth", "dense z-depth (m)")
      .output<Metrics>("metrics", "ms, measured_fraction, filled_fraction, empty_input")
      .param(report_ms_param());
}

StageSpec ip_basic_spec() {
  const IpBasicParams d;
  return StageSpec::of<IpBasic>(
             "complete.ip_basic",
             "Classical completion of Ku et al. (CRV 2018, 'fast' variant) retuned for indoor metric "
             "depth at 320x240: inversion, diamond dilation, small-hole closing and filling, "
             "large-hole filling (then nearest-pixel fill for what is left), median and bilateral "
             "(or Gaussian) blur, inversion back; measured pixels restored.")
      .optional_input<RgbImage>("rgb", "colour image (unused; accepted so completers are interchangeable)")
      .input<DepthImage>("depth", "sparse z-depth (m, 0 = invalid)")
      .output<DepthImage>("depth", "dense z-depth (m)")
      .output<Metrics>("metrics", "ms, measured_fraction, filled_fraction, empty_input")
      .param(ParamSpec::real("max_depth", d.max_depth).at_least(0.1).in("m").describe(
          "inversion offset d' = max_depth - d (paper: 100 m for KITTI); deeper input is clamped"))
      .param(ParamSpec::integer("diamond_kernel", d.diamond_kernel).range(0, 31).in("px").describe(
          "odd size of the first (diamond) dilation; 0 = off (paper: 5)"))
      .param(ParamSpec::integer("close_kernel", d.close_kernel).range(0, 31).in("px").describe(
          "odd size of the small-hole closing; 0 = off (paper: 5)"))
      .param(ParamSpec::integer("small_fill_kernel", d.small_fill_kernel).range(0, 31).in("px").describe(
          "odd size of the small-hole fill dilation; 0 = off (paper: 7)"))
      .param(ParamSpec::integer("large_fill_kernel", d.large_fill_kernel).range(0, 101).in("px").describe(
          "odd size of the large-hole fill dilation; 0 = off (paper: 31); the rest is nearest-filled"))
      .param(ParamSpec::boolean("extend_top", d.extend_top).describe(
          "extend the top valid pixel of each column to the image top (KITTI LiDAR; off indoors)"))
      .param(ParamSpec::integer("median_kernel", d.median_kernel).range(0, 5).in("px").describe(
          "median blur size: 0, 3 or 5"))
      .param(ParamSpec::string("blur", d.blur).one_of({"bilateral", "gaussian", "none"}).describe("final smoothing"))
      .param(ParamSpec::integer("blur_kernel", d.blur_kernel).range(1, 15).in("px").describe("odd final blur size"))
      .param(ParamSpec::real("bilateral_sigma_depth", d.bilateral_sigma_depth).at_least(0).in("m").describe(
          "bilateral range sigma (paper: 1.5 for outdoor ranges)"))
      .param(ParamSpec::real("bilateral_sigma_space", d.bilateral_sigma_space).at_least(0).in("px").describe(
          "bilateral spatial sigma (paper: 2.0)"))
      .param(ParamSpec::boolean("keep_measured", d.keep_measured).describe("restore measured pixels exactly"))
      .param(report_ms_param())
      .checked_by([](const Params& p, PortTypes&) { ip_params(p); });
}

StageSpec network_spec() {
  return StageSpec::of<Network>(
             "complete.network",
             "Runs a depth-completion ONNX model through OpenCV DNN. The model's card (<model>.yaml, "
             "format in docs/depth-completion.md) says how to build the input channels and read the "
             "outputs (depth, optional Laplace scale b -> confidence 'laplace_scale'). The model is "
             "loaded and dry-run at validation time, so bad files fail before the first frame.")
      .input<RgbImage>("rgb", "colour image (BGR)")
      .input<DepthImage>("depth", "sparse z-depth (m, 0 = invalid)")
      .output<DepthImage>("depth", "dense z-depth (m; 0 where the model output NaN/inf), confidence = Laplace "
                                   "scale b (m) when the model has one")
      .output<Metrics>("metrics", "ms, measured_fraction, filled_fraction, empty_input, non_finite_fraction "
                                  "(of the model's depth output)")
      .param(ParamSpec::path("model").describe("ONNX model file (opset 11-13, fixed input size)"))
      .param(ParamSpec::required("card", ParamType::Path).make_optional().describe(
          "model card (YAML); default: the model path with extension .yaml"))
      .param(ParamSpec::string("on_size_mismatch", "card").one_of({"card", "resize", "reject"}).describe(
          "frames not at the model size: as the card says, resize (and resize the output back), or reject"))
      .param(ParamSpec::boolean("keep_measured", true).describe("output = measured depth where the sparse input is valid"))
      .param(report_ms_param())
      .checked_by([](const Params& p, PortTypes&) { load_network(p); });
}

}  // namespace augplan::complete
