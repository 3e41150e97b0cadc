#include "tum_writer.hpp"

#include <spdlog/logger.h>

#include <filesystem>
#include <set>

#include "augplan/atomic_file.hpp"
#include "augplan/messages.hpp"
#include "augplan/param_set.hpp"
#include "augplan/ports.hpp"
#include "augplan/datasets/depth_decoding.hpp"
#include "augplan/datasets/image_io.hpp"
#include "augplan/datasets/tum_format.hpp"

namespace augplan::datasets {
namespace {
namespace fs = std::filesystem;

constexpr Input<DepthImage> kDepth{"depth"};
constexpr Input<RgbImage> kRgb{"rgb"};
constexpr Input<Pose> kPose{"pose"};
constexpr Input<CameraInfo> kInfo{"info"};

struct TumWriterParams {
  std::string folder = "tum";
  double depth_factor = 5000.0;  // PNG units per metre
};

const ParamSet<TumWriterParams>& tum_writer_params() {
  using P = TumWriterParams;
  static const ParamSet<P> set = ParamSet<P>()
      .bind("folder", &P::folder).as_output_path().describe("output folder (created; existing files are overwritten)")
      .bind("depth_factor", &P::depth_factor).range(1, 1e6).describe("depth PNG units per metre (TUM: 5000)");
  return set;
}

class TumWriter final : public Stage {
 public:
  explicit TumWriter(StageContext& ctx) : ctx_(ctx), params_(tum_writer_params().read(ctx.params())) {
    std::error_code ec;
    fs::create_directories(fs::path(params_.folder) / "depth", ec);
    if (!ec) fs::create_directories(fs::path(params_.folder) / "rgb", ec);
    if (ec) throw ParamError("folder", "cannot create " + params_.folder + ": " + ec.message());
  }

  void process(Io& io) override {
    const auto depth = kDepth(io);
    if (!depth) return;  // colour or pose alone: wait for a depth frame
    const std::string stem = tum_stamp_text(depth->stamp);
    if (!stems_.insert(stem).second)
      throw std::runtime_error("two depth frames with the same stamp " + stem +
                               " s; the TUM format names files by stamp (use distinct stamps)");
    std::size_t clipped = 0;
    write_png((fs::path(params_.folder) / "depth" / (stem + ".png")).string(),
              encode_depth_linear(depth->depth, 1.0 / params_.depth_factor, &clipped));
    clipped_ += clipped;
    depth_txt_ += stem + " depth/" + stem + ".png\n";

    if (const auto rgb = kRgb(io)) {
      const std::string rs = tum_stamp_text(rgb->stamp);
      write_png((fs::path(params_.folder) / "rgb" / (rs + ".png")).string(), rgb->image);
      rgb_txt_ += rs + " rgb/" + rs + ".png\n";
    }
    if (const auto pose = kPose(io)) gt_txt_ += tum_pose_line(pose->stamp, pose->T_parent_child);
    if (const auto info = kInfo(io)) {
      TumCameraFile c;
      c.camera = {info->width, info->height, info->fx, info->fy, info->cx, info->cy};
      c.depth_factor = params_.depth_factor;
      camera_ = c;
    }
    ++frames_;
  }

  void finish() override {
    const fs::path dir(params_.folder);
    const std::string rgb_hdr = "# color images\n# file: 'augplan dataset.tum_writer'\n# timestamp filename\n";
    const std::string depth_hdr = "# depth maps\n# file: 'augplan dataset.tum_writer'\n# timestamp filename\n";
    const std::string gt_hdr =
        "# ground truth trajectory (T_world_camera of the optical frame)\n"
        "# file: 'augplan dataset.tum_writer'\n# timestamp tx ty tz qx qy qz qw\n";
    write_file_atomically(dir / "depth.txt", depth_hdr + depth_txt_);
    if (!rgb_txt_.empty()) write_file_atomically(dir / "rgb.txt", rgb_hdr + rgb_txt_);
    if (!gt_txt_.empty()) write_file_atomically(dir / "groundtruth.txt", gt_hdr + gt_txt_);
    if (camera_) write_file_atomically(dir / "camera.yaml", tum_camera_yaml(*camera_));
    else if (frames_ > 0) ctx_.log().warn("no CameraInfo received: camera.yaml not written");
    if (clipped_ > 0)
      ctx_.log().warn("{} depth pixels beyond {:.2f} m did not fit 16 bits and were written as invalid (0)",
                      clipped_, 65535.0 / params_.depth_factor);
    Metrics m;
    m.set("frames_written", static_cast<double>(frames_)).set("depth_pixels_clipped", static_cast<double>(clipped_));
    ctx_.report(m);
  }

 private:
  StageContext& ctx_;
  const TumWriterParams params_;
  std::string depth_txt_, rgb_txt_, gt_txt_;
  std::optional<TumCameraFile> camera_;
  std::set<std::string> stems_;
  std::size_t frames_ = 0, clipped_ = 0;
};

}  // namespace

StageSpec tum_writer_spec() {
  StageSpec s = StageSpec::of<TumWriter>(
      "dataset.tum_writer",
      "Records depth (+ colour, pose, intrinsics) as a TUM RGB-D folder: rgb/ and depth/ PNGs named by "
      "stamp, rgb.txt, depth.txt, groundtruth.txt (T_world_camera), camera.yaml. Depth is quantised to "
      "1/depth_factor m (0.2 mm at 5000); depth beyond 65535/depth_factor m is written as invalid.");
  s.inputs = {kDepth.declare("z-depth in metres; one file per packet"),
              kRgb.optional("colour image (B, G, R), written as PNG next to the depth"),
              kPose.optional("T_world_camera, one groundtruth.txt line per packet"),
              kInfo.latched("intrinsics for camera.yaml (the latest is written)", false)};
  add_params(s, tum_writer_params());
  return s;
}

}  // namespace augplan::datasets
