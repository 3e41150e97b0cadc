#include "readers.hpp"

#include "dataset_error.hpp"
#include "file_lists.hpp"
#include "seven_scenes.hpp"
#include "tum_format.hpp"

namespace augplan::datasets {
namespace {

std::string optional_path(const Params& p, const char* key) { return p.has(key) ? p.str(key) : std::string(); }

const std::vector<std::string>& strings(const Params& p, const char* key) {
  return p.get<std::vector<std::string>>(key);
}

std::vector<std::uint16_t> invalid_values(const Params& p) {
  std::vector<std::uint16_t> out;
  for (auto v : p.get<std::vector<std::int64_t>>("invalid_values")) out.push_back(static_cast<std::uint16_t>(v));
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
  d.params = {
      ParamSpec::path("folder").describe("TUM sequence folder (holds depth.txt)"),
      ParamSpec::real("max_difference", 0.02).range(0, 10).in("s")
          .describe("largest rgb/depth timestamp difference that still pairs them (associate.py)"),
      ParamSpec::string("poses", "interpolate").one_of({"interpolate", "nearest", "none"})
          .describe("pose at the depth timestamp from groundtruth.txt: slerp between neighbours, nearest sample, or no poses"),
      ParamSpec::real("max_pose_difference", 0.02).range(0, 10).in("s")
          .describe("ground-truth samples farther than this from the frame time are not used"),
      ParamSpec::boolean("require_pose", false).describe("drop frames without a ground-truth pose"),
      ParamSpec::required("depth_scale", ParamType::Double).make_optional().in("m")
          .describe("metres per depth unit; default 1/depth_factor of camera.yaml, else 1/5000"),
      ParamSpec::string("camera", "auto").one_of({"auto", "ros_default", "fr1", "fr2", "fr3"})
          .describe("intrinsics preset; auto = camera.yaml when present, else ros_default (525, 525, 319.5, 239.5)"),
  };
  d.build = [](const Params& p) {
    TumReadOptions o;
    o.max_difference = p.real("max_difference");
    o.use_poses = p.str("poses") != "none";
    o.lookup = p.str("poses") == "nearest" ? PoseLookup::Nearest : PoseLookup::Interpolate;
    o.max_pose_difference = p.real("max_pose_difference");
    o.require_pose = p.boolean("require_pose");
    if (p.has("depth_scale")) {
      if (!(p.real("depth_scale") > 0)) throw ParamError("depth_scale", "must be positive");
      o.depth_scale = p.real("depth_scale");
    }
    o.camera = p.str("camera");
    return read_tum_folder(p.str("folder"), o);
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
  d.params = {
      ParamSpec::path("folder").describe("sequence folder (e.g. seq-01) holding frame-*.depth.png"),
      ParamSpec::boolean("poses", true).describe("read frame-*.pose.txt (each must exist)"),
  };
  d.build = [](const Params& p) { return read_seven_scenes_folder(p.str("folder"), p.boolean("poses")); };
  return d;
}

SourceDefinition nyu_raw_reader_definition() {
  SourceDefinition d;
  d.type = "dataset.nyu_raw";
  d.source_key = "depth";
  d.colour_key = "rgb";
  d.default_max_depth = 10.0;
  d.doc =
      "Reads NYU-Depth-v2 raw Kinect frames: PPM colour and 16-bit PGM raw disparity (stored little-endian, "
      "unlike standard PGM), depth = 351.3 / (1092.5 - raw) m, raw 2047 = invalid. Give file lists (rgb, "
      "depth; entries may be folders) or a raw scene folder with r-*.ppm / d-*.pgm files. Colour is not "
      "registered to depth; default intrinsics are the NYU toolbox's depth camera (582.62, 582.69, 313.04, "
      "238.44). No poses.";
  d.params = {
      ParamSpec::required("folder", ParamType::Path).make_optional()
          .describe("base folder for relative list entries; alone: a raw scene dump with r-*.ppm / d-*.pgm"),
      ParamSpec::strings("rgb", {}).describe("colour PPM files (or folders of them), one per depth file"),
      ParamSpec::strings("depth", {}).describe("raw disparity PGM files (or folders of them)"),
      ParamSpec::string("byte_order", "auto").one_of({"auto", "little", "big"})
          .describe("16-bit PGM byte order; auto picks the order that puts the samples in Kinect's 11-bit range"),
      ParamSpec::real("disparity_a", 351.3).in("m").describe("a in depth = a / (b - raw)"),
      ParamSpec::real("disparity_b", 1092.5).describe("b in depth = a / (b - raw)"),
      ParamSpec::integers("invalid_values", {2047}).range(0, 65535).describe("raw values meaning no measurement"),
      ParamSpec::real("max_difference", 0.05).range(0, 10).in("s")
          .describe("folder mode: largest colour/depth timestamp difference that pairs them"),
  };
  d.build = [](const Params& p) {
    const std::string base = optional_path(p, "folder");
    FrameSequence seq;
    if (strings(p, "depth").empty() && strings(p, "rgb").empty()) {
      if (base.empty()) throw ParamError("depth", "give depth (and rgb) files, or a raw scene folder");
      try {
        seq = read_nyu_raw_folder(base, p.real("max_difference"));
      } catch (const DatasetError& e) {
        throw ParamError("folder", e.what());
      }
    } else {
      std::vector<std::string> rgb, depth;
      try {
        rgb = expand_file_list(strings(p, "rgb"), base);
      } catch (const DatasetError& e) {
        throw ParamError("rgb", e.what());
      }
      depth = expand_file_list(strings(p, "depth"), base);
      seq = sequence_from_lists(rgb, depth, "NYU raw frames");
    }
    const std::string order = p.str("byte_order");
    seq.pgm_order = order == "little" ? ByteOrder::Little : order == "big" ? ByteOrder::Big : ByteOrder::AutoKinect;
    seq.decoding.kind = DepthDecoding::Kind::NyuDisparity;
    seq.decoding.nyu_a = p.real("disparity_a");
    seq.decoding.nyu_b = p.real("disparity_b");
    seq.decoding.invalid = invalid_values(p);
    // NYU-Depth-v2 toolbox, camera_params.m: the depth camera's intrinsics.
    seq.intrinsics = {5.8262448167737955e+02, 5.8269103270988637e+02, 3.1304475870804731e+02,
                      2.3844389626620386e+02, "NYU-Depth-v2 depth camera defaults"};
    return seq;
  };
  return d;
}

SourceDefinition frames_reader_definition() {
  SourceDefinition d;
  d.type = "dataset.frames";
  d.source_key = "depth";
  d.colour_key = "rgb";
  d.doc =
      "Reads RGB-D frames from explicit file lists (TUM-like 16-bit depth PNGs with a scale, e.g. single TUM, "
      "ICL-NUIM or SUN RGB-D samples); list entries may be folders. Optional Open3D trajectory .log for poses. "
      "Default intrinsics 525, 525, 319.5, 239.5 (TUM/ROS default; set fx, fy, cx, cy for other cameras).";
  d.params = {
      ParamSpec::required("folder", ParamType::Path).make_optional().describe("base folder for relative list entries"),
      ParamSpec::strings("rgb", {}).describe("colour images (or folders of them), one per depth file; empty = none"),
      ParamSpec::strings("depth", {}).describe("16-bit depth images (or folders of them)"),
      ParamSpec::real("depth_scale", 1.0 / 5000.0).in("m").describe("metres per depth unit (TUM 1/5000, mm 1/1000)"),
      ParamSpec::string("depth_encoding", "linear").one_of({"linear", "sun_rgbd"})
          .describe("linear: raw * depth_scale; sun_rgbd: SUN RGB-D's 3-bit rotation undone, then * depth_scale (use 0.001)"),
      ParamSpec::integers("invalid_values", {0}).range(0, 65535).describe("raw values meaning no measurement"),
      ParamSpec::required("trajectory", ParamType::Path).make_optional()
          .describe("Open3D .log with one T_world_camera per depth file"),
  };
  d.build = [](const Params& p) {
    const std::string base = optional_path(p, "folder");
    if (strings(p, "depth").empty()) throw ParamError("depth", "give at least one depth file");
    std::vector<std::string> rgb;
    try {
      rgb = expand_file_list(strings(p, "rgb"), base);
    } catch (const DatasetError& e) {
      throw ParamError("rgb", e.what());
    }
    FrameSequence seq = sequence_from_lists(rgb, expand_file_list(strings(p, "depth"), base), "frame list");
    if (!(p.real("depth_scale") > 0)) throw ParamError("depth_scale", "must be positive");
    seq.decoding.kind = p.str("depth_encoding") == "sun_rgbd" ? DepthDecoding::Kind::SunRgbd : DepthDecoding::Kind::Linear;
    seq.decoding.scale = p.real("depth_scale");
    seq.decoding.invalid = invalid_values(p);
    seq.intrinsics = {525.0, 525.0, 319.5, 239.5, "TUM/ROS default intrinsics"};
    if (p.has("trajectory")) {
      std::vector<Eigen::Isometry3d> poses;
      try {
        poses = parse_open3d_trajectory(p.str("trajectory"));
      } catch (const DatasetError& e) {
        throw ParamError("trajectory", e.what());
      }
      if (poses.size() != seq.frames.size())
        throw ParamError("trajectory", p.str("trajectory") + " holds " + std::to_string(poses.size()) +
                                           " poses for " + std::to_string(seq.frames.size()) + " depth files");
      for (std::size_t i = 0; i < poses.size(); ++i) seq.frames[i].T_world_camera = poses[i];
      seq.has_poses = true;
    }
    return seq;
  };
  return d;
}

}  // namespace augplan::datasets
