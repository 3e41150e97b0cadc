// sim.path_follower — a body moving along waypoints at constant speed.
#include <string>

#include "augplan/input_checks.hpp"
#include "augplan/messages.hpp"
#include "augplan/stage.hpp"
#include "motion_stages.hpp"
#include "stage_common.hpp"
#include "waypoint_path.hpp"

namespace augplan::motion {
namespace {

WaypointPath path_from(const Params& p) {
  const auto& m = p.get<DoubleMatrix>("waypoints");
  const std::string& yaw = p.str("yaw");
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
    if (r.size() == 4 && yaw != "travel") w.yaw = r[3] * kDegToRad;
    wps.push_back(w);
  }
  if (yaw == "waypoints" && m[0].size() != 4)
    throw ParamError("yaw", "'waypoints' needs rows [x, y, z, yaw_deg]");
  try {
    return WaypointPath(std::move(wps), p.real("speed"), p.boolean("loop"));
  } catch (const std::invalid_argument& e) {
    throw ParamError("waypoints", e.what());
  }
}

class PathFollower final : public Stage {
 public:
  explicit PathFollower(StageContext& ctx)
      : path_(path_from(ctx.params())), T_body_camera_(camera_mount_from(ctx.params()).T_body_camera()) {}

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
  s.output<VehicleState>("state", "position, velocity, yaw")
      .output<Pose>("pose", "T_world_body (body x forward, y left, z up)")
      .output<Pose>("camera_pose", "T_world_camera of the camera optical frame")
      // Bounded (yaw too): a waypoint far outside the world reaches Embree's rays, which abort.
      .param(ParamSpec::matrix("waypoints").range(-kMaxCoordinate, kMaxCoordinate).describe(
          "[[x, y, z], ...] (m) or [[x, y, z, yaw], ...] (m, deg)"))
      .param(ParamSpec::real("speed", 1.0).at_least(1e-6).in("m/s").describe("travel speed"))
      .param(ParamSpec::string("yaw", "auto").one_of({"auto", "travel", "waypoints"}).describe(
          "auto: from the waypoints when they have a 4th column, else the direction of travel"))
      .param(ParamSpec::boolean("loop", false).describe("return to the first waypoint and repeat forever"));
  add_camera_mount_params(s);
  s.checked_by([](const Params& p, PortTypes&) { path_from(p); });
  return s;
}

}  // namespace augplan::motion
