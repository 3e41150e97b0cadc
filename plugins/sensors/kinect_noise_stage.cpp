// sensor.kinect_noise — the axial Kinect noise the paper adds to synthetic depth.
#include "augplan/messages.hpp"
#include "augplan/param_set.hpp"
#include "augplan/ports.hpp"
#include "augplan/stage.hpp"
#include "kinect_noise_model.hpp"
#include "sensor_stages.hpp"

namespace augplan::sensors {
namespace {

constexpr Input<DepthImage> kDepthIn{"depth"};
constexpr Output<DepthImage> kDepthOut{"depth"};

const ParamSet<KinectNoiseParams>& kinect_params() {
  using P = KinectNoiseParams;
  static const ParamSet<P> set = ParamSet<P>()
      .bind("a", &P::a).at_least(0.0).in("m").describe("constant term of sigma_z")
      .bind("b", &P::b).at_least(0.0).in("1/m").describe("quadratic term of sigma_z")
      .bind("z0", &P::z0).in("m").describe("depth of the noise minimum")
      .bind("scale", &P::scale).at_least(0.0).describe("multiplies sigma_z (0: no noise)");
  return set;
}

class KinectNoise final : public Stage {
 public:
  explicit KinectNoise(StageContext& ctx) : ctx_(ctx), params_(kinect_params().read(ctx.params())) {}

  void process(Io& io) override {
    auto in = kDepthIn(io);
    auto out = io.make<DepthImage>();
    out->stamp = in->stamp;
    out->frame_id = in->frame_id;
    out->confidence = in->confidence;
    out->confidence_kind = in->confidence_kind;
    out->depth = apply_kinect_noise(in->depth, params_, ctx_.rng());
    kDepthOut.emit(io, std::move(out));
  }

 private:
  StageContext& ctx_;
  KinectNoiseParams params_;
};

}  // namespace

StageSpec kinect_noise_spec() {
  StageSpec s = StageSpec::of<KinectNoise>(
      "sensor.kinect_noise",
      "Adds Gaussian axial noise sigma_z(z) = scale (a + b (z - z0)^2) to every valid "
      "depth pixel: the Kinect model of Nguyen et al. (2012) without its angle term, as "
      "used by Fehr, Taubner et al. for synthetic training depth. Invalid pixels stay 0.");
  s.inputs = {kDepthIn.declare("z-depth (m, 0 = invalid)")};
  s.outputs = {kDepthOut.declare("noisy z-depth (m, 0 = invalid)")};
  add_params(s, kinect_params());
  return s;
}

}  // namespace augplan::sensors
