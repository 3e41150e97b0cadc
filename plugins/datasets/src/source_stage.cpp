#include "augplan/datasets/source_stage.hpp"

#include <spdlog/logger.h>

#include <cmath>
#include <memory>

#include "augplan/messages.hpp"
#include "augplan/ports.hpp"
#include "augplan/datasets/dataset_error.hpp"

namespace augplan::datasets {
namespace {

constexpr Output<RgbImage> kRgb{"rgb"};
constexpr Output<DepthImage> kDepth{"depth"};
constexpr Output<CameraInfo> kInfo{"info"};
constexpr Output<Pose> kPose{"pose"};
// The depth camera's frame; colour not registered to it is in a frame of its own.
constexpr const char* kCameraFrame = "camera";
constexpr const char* kColourCameraFrame = "colour_camera";

class DatasetSource final : public Stage {
 public:
  DatasetSource(StageContext& ctx, const SourceDefinition& def) : ctx_(ctx), src_(prepare_source(def, ctx.params())) {
    ctx.log().info("{}: {} frames selected of {}; intrinsics from {}", src_.seq.description,
                   src_.selection.size(), src_.seq.frames.size(), src_.seq.intrinsics.source);
  }

  void process(Io& io) override {
    while (next_ < src_.selection.size()) {
      const std::size_t k = next_++;
      RgbdFrame f;
      try {
        f = load_prepared_frame(src_, k, plan_);
      } catch (const DatasetError& e) {
        if (!src_.skip_bad_frames) throw;
        ctx_.log().warn("skipping frame {}: {}", src_.selection[k], e.what());
        ++skipped_;
        continue;
      }
      emit(io, f);
      break;
    }
    if (next_ >= src_.selection.size()) io.end_of_stream();
  }

  void finish() override {
    if (skipped_ > 0) ctx_.log().warn("{} unreadable frames were skipped", skipped_);
  }

 private:
  void emit(Io& io, const RgbdFrame& f) {
    const double stamp = src_.dataset_stamps ? f.timestamp : io.time();
    if (!f.rgb.empty()) {
      auto rgb = io.make<RgbImage>();
      rgb->stamp = stamp;
      rgb->frame_id = src_.colour_registered ? kCameraFrame : kColourCameraFrame;
      rgb->image = f.rgb;
      kRgb.emit(io, rgb);
    }
    auto depth = io.make<DepthImage>();
    depth->stamp = stamp;
    depth->frame_id = kCameraFrame;
    depth->depth = f.depth;
    kDepth.emit(io, depth);
    auto info = io.make<CameraInfo>();
    info->stamp = stamp;
    info->width = f.camera.width;
    info->height = f.camera.height;
    info->fx = f.camera.fx;
    info->fy = f.camera.fy;
    info->cx = f.camera.cx;
    info->cy = f.camera.cy;
    kInfo.emit(io, info);
    if (f.T_world_camera) {
      auto pose = io.make<Pose>();
      pose->stamp = stamp;
      pose->T_parent_child = src_.T_world_dataset * *f.T_world_camera;
      pose->frame_id = "world";
      pose->child_frame_id = kCameraFrame;
      kPose.emit(io, pose);
    }
  }

  StageContext& ctx_;
  PreparedSource src_;
  std::optional<ResizePlan> plan_;
  std::size_t next_ = 0;
  std::size_t skipped_ = 0;
};

}  // namespace

const ParamSet<SourceParams>& source_params() {
  using P = SourceParams;
  static const ParamSet<P> set = ParamSet<P>()
      .bind("start", &P::start).describe("index of the first frame to play (after association)")
      .bind("stride", &P::stride).at_least(1).describe("play every stride-th frame")
      .bind("max_frames", &P::max_frames).describe("play at most this many frames; 0 = all")
      .bind("width", &P::width).range(0, 16384).in("px").describe("output width; 0 (with height 0) = the stored size")
      .bind("height", &P::height).range(0, 16384).in("px").describe("output height; 0 (with width 0) = the stored size")
      .bind_choice("crop", &P::crop, {{"center", CropMode::Center}, {"none", CropMode::None}})
      .describe("center: crop to the output aspect ratio, then scale; none: scale only")
      .bind("fx", &P::fx).in("px").describe("override focal length x of the stored images (give fx, fy, cx, cy together)")
      .bind("fy", &P::fy).in("px").describe("override focal length y")
      .bind("cx", &P::cx).in("px").describe("override principal point x")
      .bind("cy", &P::cy).in("px").describe("override principal point y")
      .bind("max_depth", &P::max_depth).at_least(0).in("m").describe("depth beyond this becomes invalid (0); 0 = no limit")
      .bind("world_transform", &P::world_transform).with_length(7)
      .describe("T_world_dataset as [tx, ty, tz, qx, qy, qz, qw], applied to every pose "
                "(e.g. to make the dataset's world z-up)")
      .bind_choice("stamps", &P::dataset_stamps, {{"tick", false}, {"dataset", true}})
      .describe("message stamps: tick = simulated time of the tick; dataset = the frame's own timestamp")
      .bind_choice("on_error", &P::skip_bad_frames, {{"fail", false}, {"skip", true}})
      .describe("an unreadable frame while running: fail = end the run with the error; skip = log and play the next")
      .bind("colour_registered", &P::colour_registered)
      .describe("the colour is registered to the depth: rgb frame_id 'camera' (the depth's), else 'colour_camera' "
                "(default: false for 7-Scenes and NYU raw, true for the others)");
  return set;
}

Eigen::Isometry3d SourceParams::T_world_dataset() const {
  const std::vector<double>& v = world_transform;
  Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
  if (std::abs(q.norm() - 1.0) > 1e-3)
    throw ParamError("world_transform", "quaternion [qx, qy, qz, qw] must have unit norm, got norm " +
                                            std::to_string(q.norm()));
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = q.normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  return T;
}

void SourceParams::validate() const {
  const int given = fx.has_value() + fy.has_value() + cx.has_value() + cy.has_value();
  if (given != 0 && given != 4)
    throw ParamError(fx ? "fx" : "fy", "give all of fx, fy, cx, cy to override the intrinsics, or none");
  if (given == 4 && !(*fx > 0 && *fy > 0)) throw ParamError("fx", "focal lengths must be positive");
  if ((width == 0) != (height == 0))
    throw ParamError(width == 0 ? "width" : "height", "give both width and height (or neither)");
  T_world_dataset();
}

PreparedSource prepare_source(const SourceDefinition& def, const Params& p) {
  PreparedSource s;
  SourceInput in;
  try {
    in = def.build(p);
  } catch (const DatasetError& e) {
    throw ParamError(def.source_key, e.what());
  }
  s.seq = std::move(in.seq);
  const SourceParams& c = in.source;
  if (c.fx) s.seq.intrinsics = {*c.fx, *c.fy, *c.cx, *c.cy, "the stage parameters"};
  if (c.max_depth > 0) s.seq.decoding.max_depth = c.max_depth;
  s.out_width = c.width;
  s.out_height = c.height;
  s.crop = c.crop;
  s.T_world_dataset = c.T_world_dataset();
  s.dataset_stamps = c.dataset_stamps;
  s.skip_bad_frames = c.skip_bad_frames;
  s.colour_registered = c.colour_registered;
  s.colour_key = in.colour_key.empty() ? def.source_key : in.colour_key;

  if (c.start >= s.seq.frames.size())
    throw ParamError("start", "start = " + std::to_string(c.start) + " but " + s.seq.description + " has only " +
                                  std::to_string(s.seq.frames.size()) + " frames");
  s.selection = select_frames(s.seq.frames.size(), c.start, c.stride, c.max_frames);
  return s;
}

RgbdFrame load_prepared_frame(const PreparedSource& src, std::size_t k, std::optional<ResizePlan>& plan) {
  RgbdFrame f = load_frame(src.seq, src.selection.at(k));
  if (!plan) {
    // Intrinsics stated for another image size (camera.yaml) would project every pixel wrongly.
    const Intrinsics& in = src.seq.intrinsics;
    if (in.width > 0 && (in.width != f.depth.width() || in.height != f.depth.height()))
      throw DatasetError(in.source + ": says " + std::to_string(in.width) + "x" + std::to_string(in.height) +
                         ", images are " + std::to_string(f.depth.width()) + "x" + std::to_string(f.depth.height()) +
                         " (" + src.seq.frames[f.index].depth_path + "); expected the size of the stored images");
    try {
      plan = plan_resize(f.depth.width(), f.depth.height(), src.out_width, src.out_height, src.crop);
    } catch (const std::invalid_argument& e) {
      throw DatasetError(src.seq.frames[f.index].depth_path + ": " + e.what());
    }
  }
  if (f.depth.width() != plan->src_w || f.depth.height() != plan->src_h)
    throw DatasetError(src.seq.frames[f.index].depth_path + ": image is " + std::to_string(f.depth.width()) + "x" +
                       std::to_string(f.depth.height()) + " but the first frame was " + std::to_string(plan->src_w) +
                       "x" + std::to_string(plan->src_h) + "; expected every frame to have the same size");
  return resize_frame(f, *plan);
}

StageSpec make_source_spec(SourceDefinition def) {
  auto shared = std::make_shared<SourceDefinition>(std::move(def));
  StageSpec s;
  s.type = shared->type;
  s.doc = shared->doc +
          " Emits one frame per tick and ends after the last one. Colour is B, G, R; depth in "
          "metres (0 = invalid); pose = T_world_camera of the optical frame (x right, y down, z forward).";
  s.outputs = {kRgb.declare("colour image, B, G, R (only when the dataset has colour); frame_id 'camera' when "
                            "registered to the depth (colour_registered), else 'colour_camera'"),
               kDepth.declare("z-depth in metres, 0 = invalid; frame_id 'camera'"),
               kInfo.declare("pinhole intrinsics of the emitted images (after resize/crop)"),
               kPose.declare("T_world_camera (frame 'world', child 'camera'); only for frames with a pose")};
  s.params = shared->params;
  s.checked_by([shared](const Params& p, PortTypes&) {
    PreparedSource src = prepare_source(*shared, p);
    // Decode the first selected frame now, so that a wrong format or size fails validation.
    std::optional<ResizePlan> plan;
    try {
      load_prepared_frame(src, 0, plan);
    } catch (const ColourFileError& e) {
      throw ParamError(src.colour_key, e.what());
    } catch (const DatasetError& e) {
      throw ParamError(shared->source_key, e.what());
    }
  });
  s.create = [shared](StageContext& ctx) -> std::unique_ptr<Stage> {
    return std::make_unique<DatasetSource>(ctx, *shared);
  };
  return s;
}

}  // namespace augplan::datasets
