// sim.path_follower — a body moving along waypoints at constant speed.
#include <stdexcept>
#include <string>
#include <vector>

#include "augplan/input_checks.hpp"
#include "augplan/messages.hpp"
#include "augplan/param_set.hpp"
#include "augplan/stage.hpp"
#include "motion_stages.hpp"
#include "stage_common.hpp"
#include "waypoint_path.hpp"

namespace augplan::motion {
namespace {

enum class YawSource { Auto, Travel, Waypoints };

struct PathFollowerParams {
  DoubleMatrix waypoints;  // rows [x, y, z] (m) or [x, y, z, yaw] (m, deg)
  double speed = 1.0;      // m/s
  YawSource yaw = YawSource::Auto;
  bool loop = false;
  CameraMountParams camera;

  void validate() const { (void)path(); }

  /// The path the rows describe; ParamError for malformed rows or yaw without a yaw column.
  WaypointPath path() const {
    const DoubleMatrix& m = waypoints;
    if (m.empty()) throw ParamError("waypoints", "expected at least one waypoint [x, y, z] or [x, y, z, yaw]");
    std::vector<Waypoint> wps;
    for (std::size_t i = 0; i < m.size(); ++i) {
      const auto& r = m[i];
      if (r.size() != 3 && r.size() != 4)
        throw ParamError("waypoints", "row " + std::to_string(i) + " has " + std::to_string(r.size()) +
                                          " numbers; expected [x, y, z] or [x, y, z, yaw_deg]");
      if (r.size() != m[0].size())
        throw ParamError("waypoints", "row " + std::to_string(i) + " has " + std::to_string(r.size()) +
                                          " numbers but row 0 has " + std::to_string(m[0].size()) +
                                          "; give yaw on every waypoint or on none");
      Waypoint w;
      w.position = Eigen::Vector3d(r[0], r[1], r[2]);
      if (r.size() == 4 && yaw != YawSource::Travel) w.yaw = r[3] * kDegToRad;
      wps.push_back(w);
    }
    if (yaw == YawSource::Waypoints && m[0].size() != 4)
      throw ParamError("yaw", "'waypoints' needs rows [x, y, z, yaw_deg]");
    try {
      return WaypointPath(std::move(wps), speed, loop);
    } catch (const std::invalid_argument& e) {
      throw ParamError("waypoints", e.what());
    }
  }
};

const ParamSet<PathFollowerParams>& path_follower_params() {
  using P = PathFollowerParams;
  static const ParamSet<P> set = ParamSet<P>()
      // Bounded (yaw too): a waypoint far outside the world reaches Embree's rays, which abort.
      .bind("waypoints", &P::waypoints).required().range(-kMaxCoordinate, kMaxCoordinate)
      .describe("[[x, y, z], ...] (m) or [[x, y, z, yaw], ...] (m, deg)")
      .bind("speed", &P::speed).at_least(1e-6).in("m/s").describe("travel speed")
      .bind_choice("yaw", &P::yaw, {{"auto", YawSource::Auto}, {"travel", YawSource::Travel}, {"waypoints", YawSource::Waypoints}})
      .describe("auto: from the waypoints when they have a 4th column, else the direction of travel")
      .bind("loop", &P::loop).describe("return to the first waypoint and repeat forever")
      .include(&P::camera, camera_mount_params());
  return set;
}

class PathFollower final : public Stage {
 public:
  explicit PathFollower(StageContext& ctx) : PathFollower(path_follower_params().read(ctx.params())) {}

  void process(Io& io) override {
    const PathSample s = path_.sample(io.time());
    VehicleState st;
    st.position = s.position;
    st.velocity = s.velocity;
    st.yaw = s.yaw;
    emit_vehicle(io, st, T_body_camera_);
    if (s.finished) io.end_of_stream();
  }

 private:
  explicit PathFollower(const PathFollowerParams& p) : path_(p.path()), T_body_camera_(p.camera.mount().T_body_camera()) {}

  WaypointPath path_;
  Eigen::Isometry3d T_body_camera_;
};

}  // namespace

StageSpec path_follower_spec() {
  StageSpec s = StageSpec::of<PathFollower>(
      "sim.path_follower",
      "Source that moves a body along straight segments between waypoints at a constant speed, "
      "starting at the first waypoint at t = 0. Yaw faces the direction of travel, or is "
      "interpolated between per-waypoint yaws. Emits state, pose (T_world_body) and camera_pose "
      "(T_world_camera of a fixed forward-looking camera) every tick; ends the stream at the "
      "last waypoint unless it loops.");
  s.outputs = {kState.declare("position, velocity, yaw"),
               kPose.declare("T_world_body (body x forward, y left, z up)"),
               kCameraPose.declare("T_world_camera of the camera optical frame")};
  add_params(s, path_follower_params());
  return s;
}

}  // namespace augplan::motion
