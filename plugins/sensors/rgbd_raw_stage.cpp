// sensor.rgbd_raw — active-stereo RGB-D camera errors on an ideal depth image.
#include "augplan/messages.hpp"
#include "augplan/param_set.hpp"
#include "augplan/ports.hpp"
#include "augplan/stage.hpp"
#include "rgbd_raw_model.hpp"
#include "sensor_stages.hpp"

namespace augplan::sensors {
namespace {

constexpr Input<DepthImage> kDepthIn{"depth"};
constexpr Input<LabelImage> kMaterial{"material"};
constexpr Input<RgbImage> kRgb{"rgb"};
constexpr Output<DepthImage> kDepthOut{"depth"};

const ParamSet<RgbdRawParams>& rgbd_params() {
  using P = RgbdRawParams;
  static const ParamSet<P> set = ParamSet<P>()
      .bind("baseline", &P::baseline).at_least(1e-4).in("m").describe("stereo baseline (D415: 0.055, D435: 0.050)")
      .bind("focal_px", &P::focal_px).at_least(1.0).in("px").describe("focal length of the depth imagers at their matching resolution")
      .bind("disparity_sigma", &P::disparity_sigma).at_least(0.0).in("px").describe("sub-pixel RMS disparity error of the matcher")
      .bind("noise_scale", &P::noise_scale).at_least(0.0).describe("multiplies the range noise sigma (0: no noise)")
      .bind("min_range", &P::min_range).at_least(0.0).in("m").describe("closer surfaces give no return")
      .bind("max_range", &P::max_range).at_least(0.0).in("m").describe("farther surfaces give no return")
      .bind("textureless_max_range", &P::textureless_max_range).at_least(0.0).in("m").describe("textureless surfaces farther than this give holes (IR pattern too faint)")
      .bind("texture_window_radius", &P::texture_window_radius).range(1, 50).in("px").describe("half size of the window of the rgb texture measure")
      .bind("texture_threshold", &P::texture_threshold).at_least(0.0).describe("grey-level std below which an rgb window counts as textureless (0: never)")
      .bind("remove_flying_pixels", &P::remove_flying_pixels).describe("remove pixels next to depth steps")
      .bind("edge_radius", &P::edge_radius).range(1, 10).in("px").describe("neighbourhood radius of the flying-pixel test")
      .bind("edge_jump_rel", &P::edge_jump_rel).at_least(0.0).describe("depth step (fraction of z) that marks a discontinuity")
      .bind("edge_jump_abs", &P::edge_jump_abs).at_least(0.0).in("m").describe("minimum depth step that marks a discontinuity")
      .bind("dropout", &P::dropout).range(0.0, 1.0).describe("probability of a random speckle hole per valid pixel")
      .bind("far_outlier_fraction", &P::far_outlier_fraction).range(0.0, 1.0).describe("fraction of surface pixels that report an erroneous far depth")
      .bind("far_outlier_min", &P::far_outlier_min).at_least(0.0).in("m").describe("erroneous far returns are uniform in [far_outlier_min, far_outlier_max]")
      .bind("far_outlier_max", &P::far_outlier_max).at_least(0.0).in("m").describe("upper end of the erroneous far returns")
      .bind("quantization", &P::quantization).at_least(0.0).in("m").describe("output depth step (0.001: 16-bit millimetres; 0: none)");
  return set;
}

class RgbdRaw final : public Stage {
 public:
  explicit RgbdRaw(StageContext& ctx) : ctx_(ctx), params_(rgbd_params().read(ctx.params())) {}

  void process(Io& io) override {
    auto in = kDepthIn(io);
    auto mat = kMaterial(io);
    auto rgb = kRgb(io);
    if (mat && mat->meaning != "material")
      throw std::runtime_error("input 'material' carries labels meaning '" + mat->meaning +
                               "', expected 'material' (values of augplan::Material)");
    auto out = io.make<DepthImage>();
    out->stamp = in->stamp;
    out->frame_id = in->frame_id;
    RgbdRawStats st;
    out->depth = apply_rgbd_raw(in->depth, mat ? &mat->labels : nullptr, rgb ? &rgb->image : nullptr,
                                params_, ctx_.rng(), &st);
    total_.pixels += st.pixels;
    total_.valid += st.valid;
    total_.no_surface += st.no_surface;
    total_.out_of_range += st.out_of_range;
    total_.material += st.material;
    total_.textureless += st.textureless;
    total_.flying += st.flying;
    total_.dropout += st.dropout;
    total_.far_outliers += st.far_outliers;
    ++frames_;
    kDepthOut.emit(io, std::move(out));
  }

  void finish() override {
    if (frames_ == 0 || total_.pixels == 0) return;
    const double n = static_cast<double>(total_.pixels);
    Metrics m;
    m.set("frames", static_cast<double>(frames_))
        .set("valid_fraction", total_.valid / n)
        .set("no_surface_fraction", total_.no_surface / n)
        .set("out_of_range_fraction", total_.out_of_range / n)
        .set("material_fraction", total_.material / n)
        .set("textureless_fraction", total_.textureless / n)
        .set("flying_fraction", total_.flying / n)
        .set("dropout_fraction", total_.dropout / n)
        .set("far_outlier_fraction", total_.far_outliers / n);
    ctx_.report(m);
  }

 private:
  StageContext& ctx_;
  RgbdRawParams params_;
  RgbdRawStats total_;
  std::int64_t frames_ = 0;
};

}  // namespace

StageSpec rgbd_raw_spec() {
  StageSpec s = StageSpec::of<RgbdRaw>(
      "sensor.rgbd_raw",
      "Consumer active-stereo RGB-D camera (RealSense D4xx class) applied to an ideal "
      "depth image: stereo range noise sigma = z^2 sigma_d / (f b) (Keselman et al. 2017), "
      "no return on IR-absorbing and specular surfaces, holes on textureless surfaces "
      "beyond a range, flying-pixel removal at depth steps, rare erroneous far returns, "
      "min/max range, optional speckle dropout. See docs/sensors.md.");
  s.inputs = {kDepthIn.declare("ideal z-depth (m, 0 = invalid)"),
              kMaterial.optional("material labels (meaning 'material') of the same size"),
              kRgb.optional("colour image of the same size, for the texture measure")};
  s.outputs = {kDepthOut.declare("sensor depth (m, 0 = no return)")};
  add_params(s, rgbd_params());
  return s;
}

}  // namespace augplan::sensors
