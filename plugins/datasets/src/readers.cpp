#include "augplan/datasets/readers.hpp"

#include <cstdint>
#include <optional>

#include "augplan/param_set.hpp"
#include "augplan/datasets/dataset_error.hpp"
#include "augplan/datasets/file_lists.hpp"
#include "augplan/datasets/seven_scenes.hpp"
#include "augplan/datasets/tum_format.hpp"

namespace augplan::datasets {
namespace {

// Each reader's option struct: its own parameters, then the common ones (`source`, bound last).

struct TumParams {
  std::string folder;
  TumReadParams read;
  SourceParams source;
};

// Kinect factory streams (7-Scenes, NYU raw): colour from another camera than the depth.
SourceParams unregistered_source_defaults() {
  SourceParams s;
  s.colour_registered = false;
  return s;
}

struct SevenScenesParams {
  std::string folder;
  bool poses = true;
  SourceParams source = unregistered_source_defaults();
};

// dataset.nyu_raw's max_depth defaults to 10 m (the other readers': no limit).
SourceParams nyu_source_defaults() {
  SourceParams s = unregistered_source_defaults();
  s.max_depth = 10.0;
  return s;
}

struct NyuRawParams {
  std::optional<std::string> folder;  // list base; alone: a raw scene folder
  std::vector<std::string> rgb, depth;
  ByteOrder byte_order = ByteOrder::AutoKinect;
  double disparity_a = 351.3;  // m
  double disparity_b = 1092.5;
  std::vector<std::int64_t> invalid_values{2047};
  double max_difference = 0.05;  // s
  SourceParams source = nyu_source_defaults();

  void validate() const {
    if (depth.empty() && rgb.empty() && folder.value_or("").empty())
      throw ParamError("depth", "give depth (and rgb) files, or a raw scene folder");
  }
};

struct FramesParams {
  std::optional<std::string> folder;  // list base
  std::vector<std::string> rgb, depth;
  double depth_scale = 1.0 / 5000.0;  // m per unit
  DepthDecoding::Kind depth_encoding = DepthDecoding::Kind::Linear;
  std::vector<std::int64_t> invalid_values{0};
  std::optional<std::string> trajectory;
  SourceParams source;

  void validate() const {
    if (depth.empty()) throw ParamError("depth", "give at least one depth file");
    if (!(depth_scale > 0)) throw ParamError("depth_scale", "must be positive");
  }
};

const ParamSet<TumReadParams>& tum_read_params() {
  using P = TumReadParams;
  static const ParamSet<P> set = ParamSet<P>()
      .bind("max_difference", &P::max_difference).range(0, 10).in("s")
      .describe("largest rgb/depth timestamp difference that still pairs them (associate.py)")
      .bind_choice("poses", &P::poses,
                   {{"interpolate", PoseLookup::Interpolate}, {"nearest", PoseLookup::Nearest}, {"none", std::nullopt}})
      .describe("pose at the depth timestamp from groundtruth.txt: slerp between neighbours, nearest sample, or no poses")
      .bind("max_pose_difference", &P::max_pose_difference).range(0, 10).in("s")
      .describe("ground-truth samples farther than this from the frame time are not used")
      .bind("require_pose", &P::require_pose).describe("drop frames without a ground-truth pose")
      .bind("depth_scale", &P::depth_scale).in("m")
      .describe("metres per depth unit; default 1/depth_factor of camera.yaml, else 1/5000")
      .bind("camera", &P::camera).one_of({"auto", "ros_default", "fr1", "fr2", "fr3"})
      .describe("intrinsics preset; auto = camera.yaml when present, else ros_default (525, 525, 319.5, 239.5)");
  return set;
}

const ParamSet<TumParams>& tum_params() {
  using P = TumParams;
  static const ParamSet<P> set = ParamSet<P>()
      .bind("folder", &P::folder).as_path().describe("TUM sequence folder (holds depth.txt)")
      .include(&P::read, tum_read_params())
      .include(&P::source, source_params());
  return set;
}

const ParamSet<SevenScenesParams>& seven_scenes_params() {
  using P = SevenScenesParams;
  static const ParamSet<P> set = ParamSet<P>()
      .bind("folder", &P::folder).as_path().describe("sequence folder (e.g. seq-01) holding frame-*.depth.png")
      .bind("poses", &P::poses).describe("read frame-*.pose.txt (each must exist)")
      .include(&P::source, source_params());
  return set;
}

const ParamSet<NyuRawParams>& nyu_raw_params() {
  using P = NyuRawParams;
  static const ParamSet<P> set = ParamSet<P>()
      .bind("folder", &P::folder).as_path()
      .describe("base folder for relative list entries; alone: a raw scene dump with r-*.ppm / d-*.pgm")
      .bind("rgb", &P::rgb).describe("colour PPM files (or folders of them), one per depth file")
      .bind("depth", &P::depth).describe("raw disparity PGM files (or folders of them)")
      .bind_choice("byte_order", &P::byte_order,
                   {{"auto", ByteOrder::AutoKinect}, {"little", ByteOrder::Little}, {"big", ByteOrder::Big}})
      .describe("16-bit PGM byte order; auto picks the order that puts the samples in Kinect's 11-bit range")
      .bind("disparity_a", &P::disparity_a).in("m").describe("a in depth = a / (b - raw)")
      .bind("disparity_b", &P::disparity_b).describe("b in depth = a / (b - raw)")
      .bind("invalid_values", &P::invalid_values).range(0, 65535).describe("raw values meaning no measurement")
      .bind("max_difference", &P::max_difference).range(0, 10).in("s")
      .describe("folder mode: largest colour/depth timestamp difference that pairs them")
      .include(&P::source, source_params());
  return set;
}

const ParamSet<FramesParams>& frames_params() {
  using P = FramesParams;
  static const ParamSet<P> set = ParamSet<P>()
      .bind("folder", &P::folder).as_path().describe("base folder for relative list entries")
      .bind("rgb", &P::rgb).describe("colour images (or folders of them), one per depth file; empty = none")
      .bind("depth", &P::depth).describe("16-bit depth images (or folders of them)")
      .bind("depth_scale", &P::depth_scale).in("m").describe("metres per depth unit (TUM 1/5000, mm 1/1000)")
      .bind_choice("depth_encoding", &P::depth_encoding,
                   {{"linear", DepthDecoding::Kind::Linear}, {"sun_rgbd", DepthDecoding::Kind::SunRgbd}})
      .describe("linear: raw * depth_scale; sun_rgbd: SUN RGB-D's 3-bit rotation undone, then * depth_scale (use 0.001)")
      .bind("invalid_values", &P::invalid_values).range(0, 65535).describe("raw values meaning no measurement")
      .bind("trajectory", &P::trajectory).as_path().describe("Open3D .log with one T_world_camera per depth file")
      .include(&P::source, source_params());
  return set;
}

// The values were range-checked (0..65535) against the spec.
std::vector<std::uint16_t> invalid_values(const std::vector<std::int64_t>& values) {
  std::vector<std::uint16_t> out;
  for (auto v : values) out.push_back(static_cast<std::uint16_t>(v));
  return out;
}

}  // namespace

SourceDefinition tum_reader_definition() {
  SourceDefinition d;
  d.type = "dataset.tum";
  d.doc =
      "Reads a TUM RGB-D benchmark folder (rgb.txt, depth.txt, optional groundtruth.txt, 16-bit depth PNGs "
      "at 5000 units/m). Colour and depth are associated like associate.py; poses are looked up at the "
      "depth timestamp. Intrinsics: camera.yaml in the folder when present, else the TUM/ROS default "
      "525, 525, 319.5, 239.5 (or a preset).";
  d.params = tum_params().specs();
  d.build = [](const Params& p) {
    const TumParams o = tum_params().read(p);
    return SourceInput{read_tum_folder(o.folder, o.read), o.source, {}};
  };
  return d;
}

SourceDefinition seven_scenes_reader_definition() {
  SourceDefinition d;
  d.type = "dataset.7scenes";
  d.doc =
      "Reads a Microsoft 7-Scenes sequence folder (frame-NNNNNN.color.png, .depth.png in mm with 0/65535 "
      "invalid, .pose.txt 4x4 camera-to-world). Intrinsics from camera-intrinsics.txt, else fx = fy = 585, "
      "cx = 320, cy = 240. Colour is NOT registered to depth (Kinect factory streams); the intrinsics are the "
      "depth camera's.";
  d.params = seven_scenes_params().specs();
  d.build = [](const Params& p) {
    const SevenScenesParams o = seven_scenes_params().read(p);
    return SourceInput{read_seven_scenes_folder(o.folder, o.poses), o.source, {}};
  };
  return d;
}

SourceDefinition nyu_raw_reader_definition() {
  SourceDefinition d;
  d.type = "dataset.nyu_raw";
  d.source_key = "depth";
  d.doc =
      "Reads NYU-Depth-v2 raw Kinect frames: PPM colour and 16-bit PGM raw disparity (stored little-endian, "
      "unlike standard PGM), depth = 351.3 / (1092.5 - raw) m, raw 2047 = invalid. Give file lists (rgb, "
      "depth; entries may be folders) or a raw scene folder with r-*.ppm / d-*.pgm files. Colour is not "
      "registered to depth; default intrinsics are the NYU toolbox's depth camera (582.62, 582.69, 313.04, "
      "238.44). No poses.";
  d.params = nyu_raw_params().specs();
  d.build = [](const Params& p) {
    const NyuRawParams o = nyu_raw_params().read(p);
    const std::string base = o.folder.value_or("");
    FrameSequence seq;
    if (o.depth.empty() && o.rgb.empty()) {
      try {
        seq = read_nyu_raw_folder(base, o.max_difference);
      } catch (const DatasetError& e) {
        throw ParamError("folder", e.what());
      }
    } else {
      std::vector<std::string> rgb, depth;
      try {
        rgb = expand_file_list(o.rgb, base);
      } catch (const DatasetError& e) {
        throw ParamError("rgb", e.what());
      }
      depth = expand_file_list(o.depth, base);
      seq = sequence_from_lists(rgb, depth, "NYU raw frames");
    }
    seq.pgm_order = o.byte_order;
    seq.decoding.kind = DepthDecoding::Kind::NyuDisparity;
    seq.decoding.nyu_a = o.disparity_a;
    seq.decoding.nyu_b = o.disparity_b;
    seq.decoding.invalid = invalid_values(o.invalid_values);
    // NYU-Depth-v2 toolbox, camera_params.m: the depth camera's intrinsics.
    seq.intrinsics = {5.8262448167737955e+02, 5.8269103270988637e+02, 3.1304475870804731e+02,
                      2.3844389626620386e+02, "NYU-Depth-v2 depth camera defaults"};
    return SourceInput{std::move(seq), o.source, o.rgb.empty() ? "" : "rgb"};
  };
  return d;
}

SourceDefinition frames_reader_definition() {
  SourceDefinition d;
  d.type = "dataset.frames";
  d.source_key = "depth";
  d.doc =
      "Reads RGB-D frames from explicit file lists (TUM-like 16-bit depth PNGs with a scale, e.g. single TUM, "
      "ICL-NUIM or SUN RGB-D samples); list entries may be folders. Optional Open3D trajectory .log for poses. "
      "Default intrinsics 525, 525, 319.5, 239.5 (TUM/ROS default; set fx, fy, cx, cy for other cameras).";
  d.params = frames_params().specs();
  d.build = [](const Params& p) {
    const FramesParams o = frames_params().read(p);
    const std::string base = o.folder.value_or("");
    std::vector<std::string> rgb;
    try {
      rgb = expand_file_list(o.rgb, base);
    } catch (const DatasetError& e) {
      throw ParamError("rgb", e.what());
    }
    FrameSequence seq = sequence_from_lists(rgb, expand_file_list(o.depth, base), "frame list");
    seq.decoding.kind = o.depth_encoding;
    seq.decoding.scale = o.depth_scale;
    seq.decoding.invalid = invalid_values(o.invalid_values);
    seq.intrinsics = {525.0, 525.0, 319.5, 239.5, "TUM/ROS default intrinsics"};
    if (o.trajectory) {
      std::vector<Eigen::Isometry3d> poses;
      try {
        poses = parse_open3d_trajectory(*o.trajectory);
      } catch (const DatasetError& e) {
        throw ParamError("trajectory", e.what());
      }
      if (poses.size() != seq.frames.size())
        throw ParamError("trajectory", *o.trajectory + " holds " + std::to_string(poses.size()) +
                                           " poses for " + std::to_string(seq.frames.size()) + " depth files");
      for (std::size_t i = 0; i < poses.size(); ++i) seq.frames[i].T_world_camera = poses[i];
      seq.has_poses = true;
    }
    return SourceInput{std::move(seq), o.source, o.rgb.empty() ? "" : "rgb"};
  };
  return d;
}

}  // namespace augplan::datasets
