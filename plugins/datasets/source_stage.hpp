// augplan datasets — the source stage shared by all dataset readers.
//
// Timing: a reader emits exactly one frame per tick, in dataset order, starting at tick 0,
// and calls end_of_stream() in the tick of its last frame (so the run ends after that tick
// unless other sources continue). Per frame it emits `rgb` (when the dataset has colour),
// `depth`, `info`, and `pose` (when the frame has a pose). Message stamps are the tick time
// (param stamps: tick) or the dataset's own timestamp (stamps: dataset).
#pragma once

#include <Eigen/Geometry>
#include <functional>
#include <string>
#include <vector>

#include "augplan/params.hpp"
#include "augplan/stage.hpp"
#include "frame_sequence.hpp"
#include "pinhole.hpp"

namespace augplan::datasets {

/// Builds a reader's frame list from its validated params; throws ParamError or DatasetError.
using SequenceFactory = std::function<FrameSequence(const Params&)>;

struct SourceDefinition {
  std::string type;  // "dataset.tum"
  std::string doc;
  std::vector<ParamSpec> params;  // reader-specific; the common ones are appended
  SequenceFactory build;
  std::string source_key = "folder";  // the parameter blamed for DatasetErrors
  /// The list parameter that names the colour files (ColourFileErrors are blamed on it when
  /// it is set and not empty); empty: colour files come from source_key too.
  std::string colour_key;
  double default_max_depth = 0.0;     // m, 0 = no limit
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
