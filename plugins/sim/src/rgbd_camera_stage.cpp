// sim.rgbd_camera — renders colour, z-depth and material labels of a world from a pose.
#include <cmath>

#include "augplan/input_checks.hpp"
#include "augplan/messages.hpp"
#include "augplan/sim/renderer.hpp"
#include "sim_stages.hpp"

namespace augplan::sim {
namespace {

// A principal point far outside the image (1e308) makes ray directions infinite.
constexpr double kMaxPrincipalPoint = 1e5;  // px

CameraModel camera_from(const Params& p) {
  const int w = static_cast<int>(p.integer("width")), h = static_cast<int>(p.integer("height"));
  CameraModel c = CameraModel::from_hfov(w, h, p.real("hfov_deg"));
  if (p.has("fx")) {
    c.fx = p.real("fx");
    c.fy = p.has("fy") ? p.real("fy") : c.fx;
  } else if (p.has("fy")) {
    throw ParamError("fy", "fy needs fx as well (or neither: then hfov_deg decides)");
  }
  if (p.has("cx")) c.cx = p.real("cx");
  if (p.has("cy")) c.cy = p.real("cy");
  return c;
}

/// T_body_camera for pose_frame = body: body x forward, y left, z up; the optical frame looks
/// along body x, tilted down by `pitch` (rad), offset by `offset` (body frame, m).
Eigen::Isometry3d body_to_camera(const std::vector<double>& offset, double pitch) {
  Eigen::Matrix3d R_body_optical;
  R_body_optical.col(0) = Eigen::Vector3d(0, -1, 0);  // optical x = body right
  R_body_optical.col(1) = Eigen::Vector3d(0, 0, -1);  // optical y = body down
  R_body_optical.col(2) = Eigen::Vector3d(1, 0, 0);   // optical z = body forward
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()).toRotationMatrix() * R_body_optical;
  T.translation() = Eigen::Vector3d(offset[0], offset[1], offset[2]);
  return T;
}

class RgbdCamera final : public Stage {
 public:
  explicit RgbdCamera(StageContext& ctx)
      : camera_(camera_from(ctx.params())), frame_id_(ctx.params().str("frame_id")) {
    const Params& p = ctx.params();
    options_.max_depth = p.real("max_depth");
    options_.threads = static_cast<int>(p.integer("threads"));
    body_ = p.str("pose_frame") == "body";
    T_body_camera_ = body_to_camera(p.get<std::vector<double>>("camera_offset"),
                                    p.real("camera_pitch_deg") * M_PI / 180.0);
  }

  void process(Io& io) override {
    const auto world = io.input<WorldHandle>("world");
    const auto pose = io.input<Pose>("pose");
    if (!world || !world->world || !pose) return;
    const Eigen::Isometry3d T_world_camera = body_ ? pose->T_world_body * T_body_camera_ : pose->T_world_body;
    RenderOutput out;
    render(*world->world, camera_, T_world_camera, options_, out);

    auto rgb = io.make<RgbImage>();
    rgb->image = std::move(out.bgr);
    rgb->frame_id = frame_id_;
    auto depth = io.make<DepthImage>();
    depth->depth = std::move(out.depth);
    depth->frame_id = frame_id_;
    auto mat = io.make<LabelImage>();
    mat->labels = std::move(out.material);
    mat->meaning = "material";
    mat->frame_id = frame_id_;
    auto info = io.make<CameraInfo>();
    info->width = camera_.width;
    info->height = camera_.height;
    info->fx = camera_.fx;
    info->fy = camera_.fy;
    info->cx = camera_.cx;
    info->cy = camera_.cy;
    info->frame_id = frame_id_;
    auto cam_pose = io.make<Pose>();
    cam_pose->T_world_body = T_world_camera;
    cam_pose->frame_id = "world";
    cam_pose->child_frame_id = frame_id_;
    io.emit<RgbImage>("rgb", std::move(rgb));
    io.emit<DepthImage>("depth", std::move(depth));
    io.emit<LabelImage>("material", std::move(mat));
    io.emit<CameraInfo>("info", std::move(info));
    io.emit<Pose>("pose", std::move(cam_pose));
  }

 private:
  CameraModel camera_;
  RenderOptions options_;
  std::string frame_id_;
  bool body_ = false;
  Eigen::Isometry3d T_body_camera_ = Eigen::Isometry3d::Identity();
};

}  // namespace

StageSpec rgbd_camera_spec() {
  return StageSpec::of<RgbdCamera>(
             "sim.rgbd_camera",
             "Simulated RGB-D camera: ray casts the world from the given pose and emits a shaded BGR "
             "image (ambient + diffuse lights, procedural textures), ground-truth z-depth (m, 0 = no "
             "surface within max_depth), per-pixel material labels, the intrinsics and the camera pose. "
             "Deterministic. Pinhole, no distortion; default intrinsics are RealSense D415-like.")
      .latched_input<WorldHandle>("world", "the world to render (from sim.indoor_world)")
      .input<Pose>("pose",
                   "pose_frame=optical: T_world_camera of the optical frame (x right, y down, z "
                   "forward); pose_frame=body: T_world_body (x forward, y left, z up) of the vehicle")
      .output<RgbImage>("rgb", "colour, B, G, R")
      .output<DepthImage>("depth", "z-depth in metres, 0 = invalid")
      .output<CameraInfo>("info", "pinhole intrinsics")
      .output<Pose>("pose", "T_world_camera (optical frame) at capture")
      .output<LabelImage>("material", "augplan::Material per pixel (meaning = \"material\")")
      .param(ParamSpec::integer("width", 320).range(1, 8192).in("px").describe("image width"))
      .param(ParamSpec::integer("height", 240).range(1, 8192).in("px").describe("image height"))
      .param(ParamSpec::real("hfov_deg", 69.4)
                 .range(1.0, 179.0)
                 .in("deg")
                 .describe("horizontal field of view when fx is not given (square pixels, centred principal point)"))
      .param(ParamSpec::real("fx", 0).make_optional().range(1e-3, 1e6).in("px").describe("focal length x (overrides hfov_deg)"))
      .param(ParamSpec::real("fy", 0).make_optional().range(1e-3, 1e6).in("px").describe("focal length y (default fx)"))
      .param(ParamSpec::real("cx", 0).make_optional().range(-kMaxPrincipalPoint, kMaxPrincipalPoint).in("px").describe(
          "principal point x (default (width-1)/2)"))
      .param(ParamSpec::real("cy", 0).make_optional().range(-kMaxPrincipalPoint, kMaxPrincipalPoint).in("px").describe(
          "principal point y (default (height-1)/2)"))
      .param(ParamSpec::real("max_depth", 40.0).range(0.01, 1e4).in("m").describe("surfaces beyond this z-depth are not seen"))
      .param(ParamSpec::string("pose_frame", "optical")
                 .one_of({"optical", "body"})
                 .describe("what the 'pose' input is: the optical frame or the vehicle body (then camera_offset/pitch apply)"))
      .param(ParamSpec::reals("camera_offset", {0.0, 0.0, 0.0})
                 .with_length(3)
                 .range(-kMaxCoordinate, kMaxCoordinate)
                 .in("m")
                 .describe("pose_frame=body: camera position in the body frame"))
      .param(ParamSpec::real("camera_pitch_deg", 0.0)
                 .range(-90, 90)
                 .in("deg")
                 .describe("pose_frame=body: downward tilt of the camera"))
      .param(ParamSpec::integer("threads", 1).range(1, 64).describe("render threads (rows split between them)"))
      .param(ParamSpec::string("frame_id", "camera").describe("frame name stamped on the outputs"))
      .checked_by([](const Params& p, PortTypes&) {
        (void)camera_from(p);
        if (p.str("pose_frame") == "optical") {
          const auto& off = p.get<std::vector<double>>("camera_offset");
          if (off[0] != 0 || off[1] != 0 || off[2] != 0)
            throw ParamError("camera_offset", "camera_offset applies only with pose_frame: body");
          if (p.real("camera_pitch_deg") != 0)
            throw ParamError("camera_pitch_deg", "camera_pitch_deg applies only with pose_frame: body");
        }
      });
}

}  // namespace augplan::sim
