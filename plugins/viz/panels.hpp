// augplan viz — side-by-side qualitative panels (RGB | depth | other depths), like the
// qualitative figures of Fehr, Taubner et al. (colour image, measured depth, augmented depth).
#pragma once

#include <string>
#include <vector>

#include "augplan/image.hpp"

namespace augplan::viz {

enum class Colormap { Turbo, Jet, Viridis, Gray };

/// Parses "turbo", "jet", "viridis", "gray"; throws std::invalid_argument otherwise.
Colormap parse_colormap(const std::string& name);

/// Depth in metres to B, G, R: [min_depth, max_depth] spans the colormap (values outside are
/// clamped), invalid depth (0, NaN, negative) is black.
Image<std::uint8_t> colorize_depth(const Image<float>& depth, double min_depth, double max_depth, Colormap map);

/// One tile of a panel: a colour image, a depth image, or neither (drawn as a dark grey
/// "no data" tile, e.g. when an input had no packet in this tick).
struct PanelTile {
  const Image<std::uint8_t>* rgb = nullptr;
  const Image<float>* depth = nullptr;
  std::string label;
  /// Colormap range of this depth tile (m); max <= min means the panel's depth range.
  double min_value = 0.0, max_value = 0.0;
};

/// Per-pixel |a - b| (m) where both are valid (> 0, finite), else 0 (drawn black). Same size.
Image<float> absolute_difference(const Image<float>& a, const Image<float>& b);

struct PanelOptions {
  double min_depth = 0.0;  // m
  double max_depth = 5.0;  // m
  Colormap colormap = Colormap::Turbo;
  bool labels = true;  // draw each tile's label (and the depth range on depth tiles)
};

/// Tiles left to right, each tile_w x tile_h (other sizes are scaled: colour bilinear, depth
/// nearest). Result: (tiles * tile_w) x tile_h, B, G, R.
Image<std::uint8_t> compose_panel(const std::vector<PanelTile>& tiles, int tile_w, int tile_h,
                                  const PanelOptions& options);

}  // namespace augplan::viz
