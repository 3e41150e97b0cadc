// augplan collect --trajectories — every cell's flown or planned trajectory drawn top-down,
// coloured by the value of a grouping key (e.g. vars.sensor), over the horizontal ESDF slice of
// a map file (like Fig. 1 of Fehr, Taubner et al.) or over a blank metric grid.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "collect.hpp"

namespace augplan::sweep {

/// One polyline: the points of one goal_id in one trajectory CSV, world frame (m).
struct CellTrajectory {
  const Cell* cell = nullptr;
  std::filesystem::path file;
  int goal_id = 0;
  std::vector<std::array<double, 3>> points;
};

/// Every CSV directly in each done or failed cell's folder whose first line is
/// "goal_id,t,x,y,z" (what eval.planning's trajectory_file holds), split by goal_id.
/// Throws std::runtime_error naming the file and line for a malformed row.
std::vector<CellTrajectory> read_trajectories(const Collected& c);

struct TrajectoryPlotOptions {
  std::string group_key = "vars.sensor";   // colour per value; a key no cell has gives one group "(all)"
  std::optional<std::filesystem::path> map_file;  // an .augmap (maps library); none: blank grid
  std::optional<double> slice_height;      // m, world z; default: median z of the trajectories
};

struct TrajectoryPlot {
  int width = 0, height = 0;               // PNG size, pixels
  double slice_height = 0;                 // m (map only)
  double pixels_per_metre = 0;
  double x0_px = 0, y0_px = 0;             // pixel position of world (0, 0), may lie outside the image
  std::vector<std::string> groups;         // legend order
  std::vector<int> counts;                 // trajectories per group
  /// Pixel (column, row) of a world point (x, y) in m; rows grow towards -y.
  std::array<double, 2> pixel(double x, double y) const {
    return {x0_px + x * pixels_per_metre, y0_px - y * pixels_per_metre};
  }
};

/// Colour (B, G, R) of the i-th group (a 10-colour qualitative palette, repeating).
std::array<std::uint8_t, 3> group_colour(std::size_t i);

/// Draws the trajectories with a legend (group value and count), a scale bar and axes in metres
/// and writes `png`. Throws std::runtime_error when there is no trajectory or the map cannot be
/// read or was built without the maps library.
TrajectoryPlot plot_trajectories(const Collected& c, const TrajectoryPlotOptions& options,
                                 const std::filesystem::path& png);

}  // namespace augplan::sweep
