// sim.rgbd_camera — renders colour, z-depth and material labels of a world from a pose.
#include <cmath>
#include <optional>
#include <string>

#include "augplan/input_checks.hpp"
#include "augplan/messages.hpp"
#include "augplan/param_set.hpp"
#include "augplan/ports.hpp"
#include "augplan/sim/renderer.hpp"
#include "sim_stages.hpp"

namespace augplan::sim {
namespace {

// A principal point far outside the image (1e308) makes ray directions infinite.
constexpr double kMaxPrincipalPoint = 1e5;  // px

constexpr Input<WorldHandle> kWorld{"world"};
constexpr Input<Pose> kPoseIn{"pose"};
constexpr Output<RgbImage> kRgb{"rgb"};
constexpr Output<DepthImage> kDepth{"depth"};
constexpr Output<CameraInfo> kInfo{"info"};
constexpr Output<Pose> kPoseOut{"pose"};
constexpr Output<LabelImage> kMaterial{"material"};

enum class PoseFrame { Optical, Body };

struct RgbdCameraParams {
  int width = 320, height = 240;  // px
  double hfov_deg = 69.4;
  std::optional<double> fx, fy, cx, cy;  // px; absent: from hfov_deg and the image centre
  double max_depth = 40.0;               // m
  PoseFrame pose_frame = PoseFrame::Optical;
  Eigen::Vector3d camera_offset = Eigen::Vector3d::Zero();  // m, body frame (pose_frame body)
  double camera_pitch_deg = 0.0;
  int threads = 1;
  std::string frame_id = "camera";

  void validate() const {
    if (fy && !fx) throw ParamError("fy", "fy needs fx as well (or neither: then hfov_deg decides)");
    if (pose_frame == PoseFrame::Optical) {
      if (camera_offset != Eigen::Vector3d::Zero())
        throw ParamError("camera_offset", "camera_offset applies only with pose_frame: body");
      if (camera_pitch_deg != 0)
        throw ParamError("camera_pitch_deg", "camera_pitch_deg applies only with pose_frame: body");
    }
  }

  CameraModel camera() const {
    CameraModel c = CameraModel::from_hfov(width, height, hfov_deg);
    if (fx) {
      c.fx = *fx;
      c.fy = fy.value_or(c.fx);
    }
    if (cx) c.cx = *cx;
    if (cy) c.cy = *cy;
    return c;
  }
};

const ParamSet<RgbdCameraParams>& rgbd_camera_params() {
  using P = RgbdCameraParams;
  static const ParamSet<P> set = ParamSet<P>()
      .bind("width", &P::width).range(1, 8192).in("px").describe("image width")
      .bind("height", &P::height).range(1, 8192).in("px").describe("image height")
      .bind("hfov_deg", &P::hfov_deg).range(1.0, 179.0).in("deg")
      .describe("horizontal field of view when fx is not given (square pixels, centred principal point)")
      .bind("fx", &P::fx).range(1e-3, 1e6).in("px").describe("focal length x (overrides hfov_deg)")
      .bind("fy", &P::fy).range(1e-3, 1e6).in("px").describe("focal length y (default fx)")
      .bind("cx", &P::cx).range(-kMaxPrincipalPoint, kMaxPrincipalPoint).in("px")
      .describe("principal point x (default (width-1)/2)")
      .bind("cy", &P::cy).range(-kMaxPrincipalPoint, kMaxPrincipalPoint).in("px")
      .describe("principal point y (default (height-1)/2)")
      .bind("max_depth", &P::max_depth).range(0.01, 1e4).in("m").describe("surfaces beyond this z-depth are not seen")
      .bind_choice("pose_frame", &P::pose_frame, {{"optical", PoseFrame::Optical}, {"body", PoseFrame::Body}})
      .describe("what the 'pose' input is: the optical frame or the vehicle body (then camera_offset/pitch apply)")
      .bind("camera_offset", &P::camera_offset).range(-kMaxCoordinate, kMaxCoordinate).in("m")
      .describe("pose_frame=body: camera position in the body frame")
      .bind("camera_pitch_deg", &P::camera_pitch_deg).range(-90, 90).in("deg")
      .describe("pose_frame=body: downward tilt of the camera")
      .bind("threads", &P::threads).range(1, 64).describe("render threads (rows split between them)")
      .bind("frame_id", &P::frame_id).describe("frame name stamped on the outputs");
  return set;
}

/// T_body_camera for pose_frame = body: body x forward, y left, z up; the optical frame looks
/// along body x, tilted down by `pitch` (rad), offset by `offset` (body frame, m).
Eigen::Isometry3d body_to_camera(const Eigen::Vector3d& offset, double pitch) {
  Eigen::Matrix3d R_body_optical;
  R_body_optical.col(0) = Eigen::Vector3d(0, -1, 0);  // optical x = body right
  R_body_optical.col(1) = Eigen::Vector3d(0, 0, -1);  // optical y = body down
  R_body_optical.col(2) = Eigen::Vector3d(1, 0, 0);   // optical z = body forward
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()).toRotationMatrix() * R_body_optical;
  T.translation() = offset;
  return T;
}

class RgbdCamera final : public Stage {
 public:
  explicit RgbdCamera(StageContext& ctx) {
    const RgbdCameraParams p = rgbd_camera_params().read(ctx.params());
    camera_ = p.camera();
    frame_id_ = p.frame_id;
    options_.max_depth = p.max_depth;
    options_.threads = p.threads;
    body_ = p.pose_frame == PoseFrame::Body;
    T_body_camera_ = body_to_camera(p.camera_offset, p.camera_pitch_deg * M_PI / 180.0);
  }

  void process(Io& io) override {
    const auto world = kWorld(io);
    const auto pose = kPoseIn(io);
    if (!world || !world->world || !pose) return;
    const Eigen::Isometry3d T_world_camera = body_ ? pose->T_parent_child * T_body_camera_ : pose->T_parent_child;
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
    cam_pose->T_parent_child = T_world_camera;
    cam_pose->frame_id = "world";
    cam_pose->child_frame_id = frame_id_;
    kRgb.emit(io, std::move(rgb));
    kDepth.emit(io, std::move(depth));
    kMaterial.emit(io, std::move(mat));
    kInfo.emit(io, std::move(info));
    kPoseOut.emit(io, std::move(cam_pose));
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
  StageSpec s = StageSpec::of<RgbdCamera>(
      "sim.rgbd_camera",
      "Simulated RGB-D camera: ray casts the world from the given pose and emits a shaded BGR "
      "image (ambient + diffuse lights, procedural textures), ground-truth z-depth (m, 0 = no "
      "surface within max_depth), per-pixel material labels, the intrinsics and the camera pose. "
      "Deterministic. Pinhole, no distortion; default intrinsics are RealSense D415-like.");
  s.inputs = {kWorld.latched("the world to render (from sim.indoor_world)"),
              kPoseIn.declare("pose_frame=optical: T_world_camera of the optical frame (x right, y down, z "
                              "forward); pose_frame=body: T_world_body (x forward, y left, z up) of the vehicle")};
  s.outputs = {kRgb.declare("colour, B, G, R"),
               kDepth.declare("z-depth in metres, 0 = invalid"),
               kInfo.declare("pinhole intrinsics"),
               kPoseOut.declare("T_world_camera (optical frame) at capture"),
               kMaterial.declare("augplan::Material per pixel (meaning = \"material\")")};
  add_params(s, rgbd_camera_params());
  return s;
}

}  // namespace augplan::sim
