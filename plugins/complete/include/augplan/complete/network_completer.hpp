// Depth completion by an ONNX model run through OpenCV DNN, described by a ModelCard.
// One instance per stage (cv::dnn::Net is not shared between threads).
#pragma once

#include <memory>
#include <optional>

#include "augplan/image.hpp"
#include "augplan/complete/model_card.hpp"

namespace augplan::complete {

/// A model that cannot be loaded or does not match its card. what() is the full message.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct NetworkOutput {
  Image<float> depth;                // m, at the input size; > 0 except 0 where the network output NaN/inf
  std::optional<Image<float>> scale; // Laplace scale b (m), when the card declares it
  std::size_t non_finite = 0;        // NaN/inf pixels of the network's depth (at the model size)
  std::size_t model_pixels = 0;      // pixels of the network's depth (model width x height)
};

/// How one frame is run.
struct RunOptions {
  bool keep_measured = true;  // valid sparse pixels are copied to the output
  /// false: every colour channel is 0 after normalisation (raw = its card mean / scale), as in
  /// the colour dropout of training; the colour image is then not read (may be null).
  bool use_colour = true;
  bool calibrate = true;      // apply the card's calibration (if any) to b
  /// > 0 (needs a card with laplace_scale): every predicted pixel moves k scales toward the
  /// camera, z - k b, a lower bound of its depth (Laplace: P(true < z - k b) = exp(-k) / 2), so
  /// that a surface the network is unsure of is placed no farther than it may be; a pixel whose
  /// bound falls below half its depth is left invalid (0). Measured pixels kept as they are.
  double lower_bound_scales = 0.0;
  /// 0: the card's `input.downscale` (1 when it has none: the model was trained at full size).
  /// f > 1: the model runs at 1/f of the frame (which must have the card's size), padded to the
  /// card's multiple_of, for about 1/f^2 of the cost. Colour is area-averaged; each f x f cell
  /// of the sparse depth keeps its nearest valid sample (no measurement is dropped, nearer
  /// surfaces win); the model's prior is the nearest fill of that. The residual and b it
  /// predicts are upsampled bilinearly, and the residual is added to the nearest fill of the
  /// full-resolution sparse depth, so depth edges stay where they were measured.
  int downscale = 0;
  /// r > 0: every predicted pixel takes the nearest depth within r pixels (a (2r+1)^2 minimum
  /// over the completed frame, measured pixels included): at a depth edge the near surface
  /// grows by r pixels into the far one, where completion is least sure which side a pixel is
  /// on; a door jamb or a wall's end is then never thinner than measured. Measured pixels kept.
  int near_surface_px = 0;
  /// true (needs keep_measured and a card with laplace_scale): measured pixels report the
  /// card's minimum scale as b. Their depth is the measurement; the network's b there is the
  /// scale of its own prediction's error, which keep_measured replaced. The map then weighs
  /// them fully and gives them no uncertainty offset.
  bool measured_min_scale = false;
  /// true: the model runs twice, on the input and on its mirror image (left-right), and the two
  /// outputs (the mirrored one flipped back) are averaged, depth and b alike, before anything
  /// above is applied: test-time augmentation for a model trained with horizontal flips, at
  /// twice the cost. The mirror is exact (padding is re-made on the mirrored rows).
  bool flip_average = false;
};

class NetworkCompleter {
 public:
  /// Loads the model and runs a dry forward pass on zeros, checking the outputs against the
  /// card. Throws ModelError ("cannot load ONNX model ...", "... output ... has shape ...",
  /// a model path that is a folder, a dry run whose depth is NaN/inf everywhere).
  explicit NetworkCompleter(ModelCard card);
  ~NetworkCompleter();
  NetworkCompleter(const NetworkCompleter&) = delete;
  NetworkCompleter& operator=(const NetworkCompleter&) = delete;

  const ModelCard& card() const { return card_; }

  /// `bgr`: 8-bit, 3 channels; `sparse`: z-depth (m, 0 = invalid). Sizes may differ from the
  /// model's (resized when the card allows it; std::invalid_argument otherwise); the output
  /// has the size of `sparse`. keep_measured: valid sparse pixels are copied to the output.
  /// NaN/inf network depth becomes invalid (0) and is counted; throws ModelError when no
  /// pixel of the network's depth is finite, and for an OpenCV failure in the forward pass.
  /// b is floored at the card's min, then calibrated (b * scale(b)) when the card has a
  /// calibration block; this overload uses the colour and the calibration.
  NetworkOutput run(const Image<std::uint8_t>& bgr, const Image<float>& sparse, bool keep_measured);
  /// The same with options; `bgr` may be null when !opt.use_colour (std::invalid_argument
  /// otherwise).
  NetworkOutput run(const Image<std::uint8_t>* bgr, const Image<float>& sparse, const RunOptions& opt);

 private:
  struct Impl;
  ModelCard card_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace augplan::complete
