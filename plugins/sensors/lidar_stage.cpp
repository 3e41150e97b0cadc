// sensor.lidar — VLP-16-like spinning LiDAR ray-casting the simulated world.
#include <cmath>
#include <string>
#include <vector>

#include "augplan/messages.hpp"
#include "augplan/param_set.hpp"
#include "augplan/ports.hpp"
#include "augplan/stage.hpp"
#include "lidar_model.hpp"
#include "sensor_stages.hpp"

namespace augplan::sensors {
namespace {

constexpr Input<WorldHandle> kWorld{"world"};
constexpr Input<Pose> kPose{"pose"};
constexpr Output<PointCloud> kCloud{"cloud"};

const ParamSet<LidarParams>& scanner_params() {
  using P = LidarParams;
  static const ParamSet<P> set = ParamSet<P>()
      .bind("beams", &P::beams).range(1, 256).describe("number of lasers")
      .bind("elevation_min", &P::elevation_min).range(-90, 90).in("deg").describe("elevation of the lowest beam")
      .bind("elevation_max", &P::elevation_max).range(-90, 90).in("deg").describe("elevation of the highest beam")
      .bind("horizontal_resolution", &P::horizontal_resolution).range(0.01, 360).in("deg").describe("azimuth step between firings")
      .bind("min_range", &P::min_range).at_least(0.0).in("m").describe("closer returns are dropped")
      .bind("max_range", &P::max_range).at_least(0.0).in("m").describe("maximum range")
      .bind("range_noise", &P::range_noise).at_least(0.0).in("m").describe("sigma of the Gaussian range error")
      .bind("specular_returns", &P::specular_returns).describe("whether glass/mirror surfaces return")
      .bind("ir_absorbing_reflectivity", &P::ir_absorbing_reflectivity).range(0, 1)
      .describe("reflectivity used for the intensity of IR-absorbing surfaces");
  return set;
}

/// The stage's parameters: the scanner model (library API) plus how its output is placed.
struct LidarStageParams {
  LidarParams scanner;
  bool intensities = true;
  std::vector<double> mount{0, 0, 0, 0, 0, 0};  // [x, y, z, roll, pitch, yaw] (m, deg)
  std::string frame_id = "lidar";
};

const ParamSet<LidarStageParams>& lidar_params() {
  using P = LidarStageParams;
  static const ParamSet<P> set = ParamSet<P>()
      .include(&P::scanner, scanner_params())
      .bind("intensities", &P::intensities).describe("fill PointCloud::intensities (reflectivity * |cos incidence|, in [0, 1])")
      .bind("mount", &P::mount).with_length(6).describe("T_body_sensor as [x, y, z, roll, pitch, yaw] (m, deg)")
      .bind("frame_id", &P::frame_id).describe("frame_id of the output cloud");
  return set;
}

// [x, y, z, roll, pitch, yaw] (m, deg) -> T_body_sensor, rotation R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Isometry3d mount_transform(const std::vector<double>& m) {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(m[0], m[1], m[2]);
  T.linear() = (Eigen::AngleAxisd(m[5] * kDeg, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(m[4] * kDeg, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(m[3] * kDeg, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return T;
}

class Lidar final : public Stage {
 public:
  explicit Lidar(StageContext& ctx)
      : ctx_(ctx), params_(lidar_params().read(ctx.params())), T_body_sensor_(mount_transform(params_.mount)) {}

  void process(Io& io) override {
    auto world = kWorld(io);
    auto pose = kPose(io);
    if (!world->world) throw std::runtime_error("input 'world' holds no world model");
    const Eigen::Isometry3d T_world_sensor = pose->T_parent_child * T_body_sensor_;
    LidarScan scan = simulate_lidar(*world->world, T_world_sensor, params_.scanner, ctx_.rng());
    auto out = io.make<PointCloud>();
    out->stamp = pose->stamp;
    out->points = std::move(scan.points);
    if (params_.intensities) out->intensities = std::move(scan.intensities);
    out->T_world_sensor = T_world_sensor;
    out->frame_id = params_.frame_id;
    kCloud.emit(io, std::move(out));
  }

 private:
  StageContext& ctx_;
  LidarStageParams params_;
  Eigen::Isometry3d T_body_sensor_;
};

}  // namespace

StageSpec lidar_spec() {
  StageSpec s = StageSpec::of<Lidar>(
      "sensor.lidar",
      "Spinning multi-beam LiDAR (Velodyne VLP-16 class) simulated by ray casting the "
      "world: beams evenly spaced in elevation, a full revolution per call at a fixed "
      "horizontal resolution, Gaussian range noise, no return on specular surfaces. "
      "Sensor frame x forward, y left, z up; the whole revolution is taken at one pose.");
  s.inputs = {kWorld.latched("ground-truth world geometry"),
              kPose.declare("T_world_body of the carrier; the scanner sits at 'mount' in it")};
  s.outputs = {kCloud.declare("returns in the sensor frame, with T_world_sensor")};
  add_params(s, lidar_params());
  return s;
}

}  // namespace augplan::sensors
