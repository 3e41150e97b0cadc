// The YAML card that ships next to a depth-completion ONNX model (<model>.yaml): how to build
// the input tensor and how to read the outputs. Format: docs/depth-completion.md.
#pragma once

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "augplan/complete/scale_calibration.hpp"

namespace augplan::complete {

/// A bad card: `key` is the dotted key inside the card ("input.channels[2].source"), what()
/// is the full message "card 'PATH': KEY: problem".
class CardError : public std::runtime_error {
 public:
  CardError(const std::filesystem::path& card, const std::string& key, const std::string& problem);
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

enum class ChannelSource { Red, Green, Blue, Grey, SparseDepth, ValidMask, PriorNearest };
const char* to_string(ChannelSource s);

/// One input channel: value = (raw * scale - mean) / std, where raw is the 8-bit colour value
/// (0..255), the depth in metres (0 where invalid) or the mask (0 / 1).
struct ChannelSpec {
  ChannelSource source = ChannelSource::Red;
  double scale = 1.0;  // default: 1/255 for colour, 1/z_max for depth, 1 for the mask
  double mean = 0.0;
  double std = 1.0;
};

enum class DepthOutputMode { Absolute, Residual };

struct ModelCard {
  std::filesystem::path card_path;
  std::filesystem::path model_path;  // absolute
  double z_max = 10.0;               // m
  int width = 0, height = 0;         // model input size (px), fixed (no dynamic axes)
  int multiple_of = 16;
  /// input.downscale f: the model was trained to run at 1/f of width x height (complete.network
  /// `downscale`, which takes this value unless set); 1 = at full size.
  int downscale = 1;
  bool resize_on_mismatch = true;    // else frames of another size are rejected
  std::string input_name;            // empty: the model's only input
  std::vector<ChannelSpec> channels;
  /// input.colour_free: trained with colour dropout, so the colour channels may be given at
  /// their mean (normalised value 0) when the colour image is missing or not registered.
  bool colour_free = false;
  DepthOutputMode depth_mode = DepthOutputMode::Absolute;
  std::string depth_output;          // output names; empty: the model's outputs in order
  bool has_laplace_scale = false;
  std::string scale_output;
  double min_scale = 1e-3;           // m, floor of the predicted Laplace scale
  std::optional<ScaleCalibration> calibration;  // applied to b after the floor

  bool has_colour_channels() const;

  int output_count() const { return has_laplace_scale ? 2 : 1; }
};

/// Reads and checks a card. `model_override` (optional) replaces the card's `model` entry.
/// Throws CardError.
ModelCard load_model_card(const std::filesystem::path& card, const std::filesystem::path& model_override = {});

/// The card path for a model when none is given: same folder and stem, extension .yaml.
std::filesystem::path default_card_path(const std::filesystem::path& model);

}  // namespace augplan::complete
