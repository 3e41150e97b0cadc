// complete.nearest, complete.ip_basic, complete.network: rgb + sparse depth in, dense depth
// (+ optional confidence) and metrics out.
#include "augplan/complete/complete_stages.hpp"

#include <spdlog/logger.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>

#include "augplan/messages.hpp"
#include "augplan/param_set.hpp"
#include "augplan/ports.hpp"
#include "augplan/resource_cache.hpp"
#include "augplan/complete/ip_basic.hpp"
#include "augplan/complete/nearest_fill.hpp"
#include "augplan/complete/network_completer.hpp"

namespace augplan::complete {
namespace {

using Clock = std::chrono::steady_clock;

// Ports shared by the three completers, so that they stay interchangeable.
constexpr Input<RgbImage> kRgb{"rgb"};
constexpr Input<DepthImage> kSparse{"depth"};
constexpr Output<DepthImage> kDense{"depth"};
constexpr Output<Metrics> kMetrics{"metrics"};

/// The metrics option every completer has (its last parameter).
struct ReportParams {
  bool report_ms = true;
};

const ParamSet<ReportParams>& report_params() {
  static const ParamSet<ReportParams> set = ParamSet<ReportParams>()
      .bind("report_ms", &ReportParams::report_ms)
      .describe("add the wall-clock time (ms) to the metrics (off: metrics files are byte-identical between runs)");
  return set;
}

struct IpBasicStageParams {
  IpBasicParams ip;
  ReportParams report;
};

const ParamSet<IpBasicParams>& ip_basic_params() {
  using P = IpBasicParams;
  static const ParamSet<P> set = ParamSet<P>()
      .bind("max_depth", &P::max_depth).at_least(0.1).in("m")
      .describe("inversion offset d' = max_depth - d (paper: 100 m for KITTI); deeper input is clamped")
      .bind("diamond_kernel", &P::diamond_kernel).range(0, 31).in("px")
      .describe("odd size of the first (diamond) dilation; 0 = off (paper: 5)")
      .bind("close_kernel", &P::close_kernel).range(0, 31).in("px")
      .describe("odd size of the small-hole closing; 0 = off (paper: 5)")
      .bind("small_fill_kernel", &P::small_fill_kernel).range(0, 31).in("px")
      .describe("odd size of the small-hole fill dilation; 0 = off (paper: 7)")
      .bind("large_fill_kernel", &P::large_fill_kernel).range(0, 101).in("px")
      .describe("odd size of the large-hole fill dilation; 0 = off (paper: 31); the rest is nearest-filled")
      .bind("extend_top", &P::extend_top)
      .describe("extend the top valid pixel of each column to the image top (KITTI LiDAR; off indoors)")
      .bind("median_kernel", &P::median_kernel).range(0, 5).in("px").describe("median blur size: 0, 3 or 5")
      .bind("blur", &P::blur).one_of({"bilateral", "gaussian", "none"}).describe("final smoothing")
      .bind("blur_kernel", &P::blur_kernel).range(1, 15).in("px").describe("odd final blur size")
      .bind("bilateral_sigma_depth", &P::bilateral_sigma_depth).at_least(0).in("m")
      .describe("bilateral range sigma (paper: 1.5 for outdoor ranges)")
      .bind("bilateral_sigma_space", &P::bilateral_sigma_space).at_least(0).in("px")
      .describe("bilateral spatial sigma (paper: 2.0)")
      .bind("keep_measured", &P::keep_measured).describe("restore measured pixels exactly");
  return set;
}

const ParamSet<IpBasicStageParams>& ip_basic_stage_params() {
  using P = IpBasicStageParams;
  static const ParamSet<P> set =
      ParamSet<P>().include(&P::ip, ip_basic_params()).include(&P::report, report_params());
  return set;
}

/// What complete.network does with frames not at the model's input size.
enum class SizeMismatch { Card, Resize, Reject };
/// Whether complete.network feeds the colour image (docs/depth-completion.md, "Colour-free input").
enum class ColourMode { Auto, Use, Ignore };

struct NetworkParams {
  std::string model;
  std::optional<std::string> card;  // default: the model path with extension .yaml
  SizeMismatch on_size_mismatch = SizeMismatch::Card;
  ColourMode colour = ColourMode::Auto;
  RunOptions run;  // use_colour is decided per frame (colour)
  ReportParams report;
};

const ParamSet<NetworkParams>& network_params() {
  using P = NetworkParams;
  static const ParamSet<P> set = ParamSet<P>()
      .bind("model", &P::model).as_path().describe("ONNX model file (opset 11-13, fixed input size)")
      .bind("card", &P::card).as_path().describe("model card (YAML); default: the model path with extension .yaml")
      .bind_choice("on_size_mismatch", &P::on_size_mismatch,
                   {{"card", SizeMismatch::Card}, {"resize", SizeMismatch::Resize}, {"reject", SizeMismatch::Reject}})
      .describe("frames not at the model size: as the card says, resize (and resize the output back), or reject")
      .bind("keep_measured", &P::run, &RunOptions::keep_measured).describe("output = measured depth where the sparse input is valid")
      .bind_choice("colour", &P::colour, {{"auto", ColourMode::Auto}, {"use", ColourMode::Use}, {"ignore", ColourMode::Ignore}})
      .describe("auto: use the colour when it is registered to the depth (same frame_id), else feed the colour "
                "channels at their mean if the card is colour_free; use: always; ignore: never (needs a "
                "colour_free card; rgb may then be left unconnected)")
      .bind_choice("calibration", {{"card", true}, {"none", false}}, &P::run, &RunOptions::calibrate)
      .describe("card: apply the card's calibration block to b (when it has one); none: the raw b (for fitting it)")
      .bind("lower_bound_scales", &P::run, &RunOptions::lower_bound_scales).range(0.0, 10.0)
      .describe("k > 0: predicted pixels output z - k b, a lower bound of their depth (Laplace P = exp(-k)/2), and "
                "invalid (0) where that is below z/2; measured pixels unchanged; 0 = off (needs a laplace_scale card)")
      .bind("downscale", &P::run, &RunOptions::downscale).range(0, 4)
      .describe("0: the card's input.downscale (1 when it has none); f > 1: run the model at 1/f of the frame (about 1/f^2 of the time; frames at the card's size): "
                "nearest valid sparse sample per f x f cell, residual and b upsampled onto the full-size nearest fill")
      .bind("measured_min_scale", &P::run, &RunOptions::measured_min_scale)
      .describe("measured pixels output the card's minimum Laplace scale as b (their depth is the measurement); "
                "needs keep_measured and a laplace_scale card")
      .bind("near_surface_px", &P::run, &RunOptions::near_surface_px).range(0, 20).in("px")
      .describe("r > 0: predicted pixels take the nearest depth within r pixels (measured ones included), so a "
                "near surface grows r pixels into the far one at depth edges; 0 = off")
      .bind("flip_average", &P::run, &RunOptions::flip_average)
      .describe("run the model on the frame and on its mirror image and average the two outputs (depth and b; "
                "test-time augmentation for a model trained with flips); twice the model's time")
      .include(&P::report, report_params());
  return set;
}

// Shared output step: metrics with fill statistics (and the time when asked); `non_finite`
// (network only): the fraction of the model's depth output that was NaN/inf.
void emit_result(Io& io, const DepthImage& sparse, Image<float> dense, std::optional<Image<float>> scale,
                 Clock::time_point t0, bool report_ms, std::optional<double> non_finite = std::nullopt,
                 std::optional<bool> colour_used = std::nullopt) {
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
  if (colour_used) m->set("colour_used", *colour_used ? 1.0 : 0.0);
  kDense.emit(io, std::move(out));
  kMetrics.emit(io, std::move(m));
}

class Nearest final : public Stage {
 public:
  explicit Nearest(StageContext& ctx) : report_ms_(report_params().read(ctx.params()).report_ms) {}
  void process(Io& io) override {
    auto sparse = kSparse(io);
    if (!sparse) return;
    const auto t0 = Clock::now();
    NearestFillResult r = nearest_fill(sparse->depth);
    emit_result(io, *sparse, std::move(r.depth), std::nullopt, t0, report_ms_);
  }

 private:
  bool report_ms_;
};

class IpBasic final : public Stage {
 public:
  explicit IpBasic(StageContext& ctx) : params_(ip_basic_stage_params().read(ctx.params())) {}
  void process(Io& io) override {
    auto sparse = kSparse(io);
    if (!sparse) return;
    const auto t0 = Clock::now();
    Image<float> dense = ip_basic_complete(sparse->depth, params_.ip);
    emit_result(io, *sparse, std::move(dense), std::nullopt, t0, params_.report.report_ms);
  }

 private:
  IpBasicStageParams params_;
};

// The card for the stage's model; errors are ParamErrors on `card` or `model`.
ModelCard network_card(const NetworkParams& o) {
  const std::filesystem::path model = o.model;
  const std::filesystem::path card = o.card ? std::filesystem::path(*o.card) : default_card_path(model);
  ModelCard c;
  try {
    c = load_model_card(card, model);
  } catch (const CardError& e) {
    throw ParamError(o.card ? "card" : "model", e.what());
  }
  if (o.on_size_mismatch != SizeMismatch::Card) c.resize_on_mismatch = o.on_size_mismatch == SizeMismatch::Resize;
  return c;
}

// A network session for one stage at a time, from the process's pool: loading and the dry
// forward pass are paid once per process and model (validation, then every episode), not per
// run. A session's results do not depend on what it computed before. `p` (all of the stage's
// params) keys the pool; `o` is the same params read.
std::shared_ptr<NetworkCompleter> load_network(const Params& p, const NetworkParams& o) {
  try {
    return ResourceCache::process().exclusive<NetworkCompleter>(
        "complete.network", resource_key(p), [&] { return std::make_shared<NetworkCompleter>(network_card(o)); });
  } catch (const ModelError& e) {
    throw ParamError("model", e.what());
  }
}

// The colour modes a card and a wiring allow; ParamError on `colour` otherwise. A card without
// colour channels takes any mode (it never reads the colour).
void check_colour(const NetworkParams& o, const ModelCard& card, bool rgb_connected) {
  if (!card.has_colour_channels() || card.colour_free) {
    if (o.colour == ColourMode::Use && !rgb_connected && card.has_colour_channels())
      throw ParamError("colour", "'use' needs the rgb input connected");
    return;
  }
  const std::string why = "the card '" + card.card_path.string() +
                          "' does not say input.colour_free: true (its model was not trained with colour dropout)";
  if (o.colour == ColourMode::Ignore) throw ParamError("colour", "'ignore' feeds the colour channels at their mean, but " + why);
  if (!rgb_connected)
    throw ParamError("colour", "the rgb input is not connected, and the colour cannot be left out: " + why);
}

// What the card must offer for these params; ParamError otherwise.
void check_card(const NetworkParams& o, const ModelCard& card, bool rgb_connected) {
  check_colour(o, card, rgb_connected);
  const std::pair<bool, const char*> needs_scale[] = {{o.run.lower_bound_scales > 0, "lower_bound_scales"},
                                                      {o.run.measured_min_scale, "measured_min_scale"}};
  for (const auto& [on, key] : needs_scale)
    if (on && !card.has_laplace_scale)
      throw ParamError(key, "needs a model whose card has output.laplace_scale; '" + card.card_path.string() + "' has none");
  if (o.run.measured_min_scale && !o.run.keep_measured)
    throw ParamError("measured_min_scale", "needs keep_measured: true (only kept measurements are measured pixels)");
}

class Network final : public Stage {
 public:
  explicit Network(StageContext& ctx)
      : ctx_(ctx), params_(network_params().read(ctx.params())), net_(load_network(ctx.params(), params_)),
        rgb_connected_(ctx.port_types().inputs.count(kRgb.name()) > 0) {
    check_card(params_, net_->card(), rgb_connected_);
  }
  void process(Io& io) override {
    auto rgb = kRgb(io);
    auto sparse = kSparse(io);
    if (!sparse || !kSparse.fresh(io)) return;
    const std::optional<bool> use = use_colour(rgb.get(), *sparse);
    if (!use) return;  // the colour is needed and has not come
    const auto t0 = Clock::now();
    RunOptions opt = params_.run;
    opt.use_colour = *use;
    NetworkOutput r = net_->run(rgb ? &rgb->image : nullptr, sparse->depth, opt);
    const double non_finite = r.model_pixels ? static_cast<double>(r.non_finite) / r.model_pixels : 0.0;
    if (r.non_finite > 0 && !warned_) {  // once; the metrics carry it per frame
      ctx_.log().warn("model '{}' output NaN/inf depth at {} of {} pixels; those pixels are left invalid (0)",
                      net_->card().model_path.string(), r.non_finite, r.model_pixels);
      warned_ = true;
    }
    emit_result(io, *sparse, std::move(r.depth), std::move(r.scale), t0, params_.report.report_ms, non_finite, *use);
  }

 private:
  // Whether this frame's colour is fed; nullopt: it is needed but absent (skip the frame).
  // Registered colour shares the depth's frame_id (the ROS convention for registered depth).
  std::optional<bool> use_colour(const RgbImage* rgb, const DepthImage& depth) {
    const ModelCard& card = net_->card();
    if (!card.has_colour_channels() || params_.colour == ColourMode::Ignore) return false;
    if (params_.colour == ColourMode::Use) return rgb ? std::optional<bool>(true) : std::nullopt;
    if (!rgb) return card.colour_free ? std::optional<bool>(false) : std::nullopt;
    if (rgb->frame_id == depth.frame_id) return true;
    if (card.colour_free) return false;
    if (!warned_colour_) {
      ctx_.log().warn("the colour image (frame '{}') is not registered to the depth (frame '{}'), but the card '{}' "
                      "is not colour_free, so the colour is used anyway (colour: auto); the metrics say colour_used",
                      rgb->frame_id, depth.frame_id, card.card_path.string());
      warned_colour_ = true;
    }
    return true;
  }

  StageContext& ctx_;
  const NetworkParams params_;
  std::shared_ptr<NetworkCompleter> net_;
  bool rgb_connected_;
  bool warned_ = false;
  bool warned_colour_ = false;
};

constexpr const char* kUnusedRgb = "colour image (unused; accepted so completers are interchangeable)";
constexpr const char* kSparseDoc = "sparse z-depth (m, 0 = invalid)";
constexpr const char* kMetricsDoc = "ms, measured_fraction, filled_fraction, empty_input";

}  // namespace

StageSpec nearest_spec() {
  StageSpec s = StageSpec::of<Nearest>(
      "complete.nearest",
      "Fills every pixel with the depth of its nearest valid pixel (exact Euclidean distance "
      "transform, Felzenszwalb & Huttenlocher 2012). Measured pixels are kept exactly. With no "
      "valid input pixel the output is all-invalid and metrics report empty_input = 1.");
  s.inputs = {kRgb.optional(kUnusedRgb), kSparse.declare(kSparseDoc)};
  s.outputs = {kDense.declare("dense z-depth (m)"), kMetrics.declare(kMetricsDoc)};
  add_params(s, report_params());
  return s;
}

StageSpec ip_basic_spec() {
  StageSpec s = StageSpec::of<IpBasic>(
      "complete.ip_basic",
      "Classical completion of Ku et al. (CRV 2018, 'fast' variant) retuned for indoor metric "
      "depth at 320x240: inversion, diamond dilation, small-hole closing and filling, "
      "large-hole filling (then nearest-pixel fill for what is left), median and bilateral "
      "(or Gaussian) blur, inversion back; measured pixels restored.");
  s.inputs = {kRgb.optional(kUnusedRgb), kSparse.declare(kSparseDoc)};
  s.outputs = {kDense.declare("dense z-depth (m)"), kMetrics.declare(kMetricsDoc)};
  add_params(s, ip_basic_stage_params());
  return s;
}

StageSpec network_spec() {
  StageSpec s = StageSpec::of<Network>(
      "complete.network",
      "Runs a depth-completion ONNX model through OpenCV DNN. The model's card (<model>.yaml, "
      "format in docs/depth-completion.md) says how to build the input channels and read the "
      "outputs (depth, optional Laplace scale b -> confidence 'laplace_scale'). With the card's "
      "calibration block, b_out = b * scale(b) (piecewise-linear in log b; calibration: none gives "
      "the raw b). colour: auto uses the colour when its frame_id is the depth's (registered), and "
      "otherwise feeds the colour channels at their card mean when the card is colour_free (else "
      "uses it, with one warning); ignore never reads it (colour_free cards only). The model is "
      "loaded and dry-run at validation time, so bad files fail before the first frame.");
  s.inputs = {kRgb.optional("colour image (BGR); frame_id = the depth's when registered; may be left out "
                            "with colour: ignore or auto and a colour_free card"),
              kSparse.declare(kSparseDoc)};
  s.outputs = {kDense.declare("dense z-depth (m; 0 where the model output NaN/inf), confidence = Laplace "
                              "scale b (m) when the model has one"),
               kMetrics.declare(std::string(kMetricsDoc) +
                                ", non_finite_fraction (of the model's depth output), colour_used (0/1)")};
  add_params(s, network_params());
  s.checked_by([](const Params& p, PortTypes& types) {
    const NetworkParams o = network_params().read(p);
    check_card(o, load_network(p, o)->card(), types.inputs.count(kRgb.name()) > 0);
  });
  return s;
}

}  // namespace augplan::complete
