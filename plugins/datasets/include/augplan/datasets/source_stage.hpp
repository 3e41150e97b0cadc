// augplan datasets — the source stage shared by all dataset readers.
//
// Timing: a reader emits exactly one frame per tick, in dataset order, starting at tick 0,
// and calls end_of_stream() in the tick of its last frame (so the run ends after that tick
// unless other sources continue). Per frame it emits `rgb` (when the dataset has colour; frame_id
// "camera" when registered to the depth, else "colour_camera"), `depth` (frame_id "camera"),
// `depth`, `info`, and `pose` (when the frame has a pose). Message stamps are the tick time
// (param stamps: tick) or the dataset's own timestamp (stamps: dataset).
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "augplan/param_set.hpp"
#include "augplan/stage.hpp"
#include "augplan/datasets/frame_sequence.hpp"
#include "augplan/datasets/pinhole.hpp"

namespace augplan::datasets {

/// The parameters every reader has, after its own: selection, output size, intrinsics
/// override, depth limit, world transform, stamps and error handling. A reader's option struct
/// holds them as a member `source` bound last with include(&P::source, source_params()); its
/// initialiser of that member gives the reader's defaults (e.g. NYU's max_depth).
struct SourceParams {
  std::size_t start = 0;
  std::size_t stride = 1;
  std::size_t max_frames = 0;  // 0 = all
  int width = 0, height = 0;   // px, 0 = stored size
  CropMode crop = CropMode::Center;
  std::optional<double> fx, fy, cx, cy;  // px; all four or none
  double max_depth = 0.0;                // m, 0 = no limit
  std::vector<double> world_transform{0, 0, 0, 0, 0, 0, 1};  // [tx, ty, tz, qx, qy, qz, qw]
  bool dataset_stamps = false;   // stamps: dataset (else tick)
  bool skip_bad_frames = false;  // on_error: skip (else fail)
  /// The colour is registered to the depth (same camera, pixel for pixel): the rgb message gets
  /// the depth's frame_id "camera", else "colour_camera" (the ROS convention for registered
  /// depth; complete.network's colour: auto reads it). Default per reader.
  bool colour_registered = true;

  /// T_world_dataset from world_transform; throws ParamError for a quaternion of non-unit norm.
  Eigen::Isometry3d T_world_dataset() const;
  /// Throws ParamError for a partial intrinsics override, non-positive focal lengths, only one
  /// of width/height, or a bad world_transform.
  void validate() const;
};

const ParamSet<SourceParams>& source_params();

/// What a reader makes of its validated params: its frame list and the common parameters.
struct SourceInput {
  FrameSequence seq;
  SourceParams source;
  /// The parameter blamed for errors in a colour file (the reader's colour list, when the user
  /// gave one); empty: SourceDefinition::source_key.
  std::string colour_key;
};

/// Reads a reader's params (its ParamSet) and builds its frame list; throws ParamError or
/// DatasetError.
using SequenceFactory = std::function<SourceInput(const Params&)>;

struct SourceDefinition {
  std::string type;  // "dataset.tum"
  std::string doc;
  std::vector<ParamSpec> params;  // the reader's ParamSet's specs, the common ones included
  SequenceFactory build;
  std::string source_key = "folder";  // the parameter blamed for DatasetErrors
};

/// A reader's frames with the common parameters applied (selection, intrinsics override,
/// max_depth, world transform).
struct PreparedSource {
  FrameSequence seq;
  std::vector<std::size_t> selection;  // indices into seq.frames, in play order
  int out_width = 0, out_height = 0;   // 0 = stored size
  CropMode crop = CropMode::Center;
  Eigen::Isometry3d T_world_dataset = Eigen::Isometry3d::Identity();
  bool dataset_stamps = false;
  bool skip_bad_frames = false;
  bool colour_registered = true;
  std::string colour_key;  // the parameter blamed for errors in colour files
};

/// Applies the common parameters; throws ParamError (DatasetErrors are reported on
/// def.source_key).
PreparedSource prepare_source(const SourceDefinition& def, const Params& params);

/// Loads selected frame k (position in the selection) with resizing; `plan` is computed
/// from the first frame's size when empty (which must be the size the intrinsics state, when
/// they state one) and then enforced for every frame.
RgbdFrame load_prepared_frame(const PreparedSource& src, std::size_t k, std::optional<ResizePlan>& plan);

/// The stage spec: common params, outputs, check hook (parses the index, checks the selected
/// files exist and decodes the first selected frame), and the stage itself.
StageSpec make_source_spec(SourceDefinition def);

}  // namespace augplan::datasets
