// augplan explore — optimistic geodesic cost-to-go to the goal ("freespace assumption").
//
// Greedy progress toward the goal in a straight line has local minima: a sofa or a wall between
// the vehicle and the goal, a room whose door is behind the vehicle. Planning with the freespace
// assumption removes them (Stentz, "Optimal and efficient path planning for partially-known
// environments", ICRA 1994; Koenig & Likhachev, "D* Lite", AAAI 2002; Koenig, Tovey & Smirnov,
// "Performance bounds for planning in unknown terrain", AIJ 2003): unobserved space counts as
// free, observed obstacles block, and the shortest path to the goal on that optimistic map gives
// every point a cost-to-go. The cost-to-go never has a local minimum other than the goal, and as
// surfaces get observed the path bends around them toward the frontier that is still open —
// the vehicle explores exactly where the goal might be reachable.
//
// Here: a horizontal 2-D grid over the box spanned by the vehicle, the goal and the map's bounds
// (plus a margin),
// at the flight heights (the slab between vehicle and goal height +- the collision radius). A
// cell is blocked when any sample in it sees an observed obstacle (see observe()); blocked cells
// are inflated by the collision radius less half a cell (optimistic: doorways stay open), and
// an 8-connected Dijkstra from the goal cell (no corner cutting) gives the cost-to-go in metres.
// World frame, metres. Deterministic; cheap (about 5 k cells at 0.2 m).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "augplan/map_query.hpp"

namespace augplan::explore {

struct CostToGoOptions {
  double resolution = 0.2;  // m, grid cell size
  double margin = 3.0;      // m, grid extends this far beyond the vehicle-goal(-map) box
  double radius = 0.3;      // m, collision radius (inflation = radius - resolution / 2)
  /// The box also covers the map's bounds(): detours beyond the vehicle-goal box stay on the grid.
  bool cover_map = true;
  double max_extent = 60.0;  // m, largest grid side (the part around vehicle and goal is kept)
  /// Clearance preference: a step into a cell at distance c < clearance from the nearest observed
  /// obstacle costs (1 + clearance_weight (1 - c / clearance)) times its length, so the path
  /// keeps to the middle of corridors and doors. 0 for either = plain shortest paths.
  double clearance = 1.0;       // m
  double clearance_weight = 2.0;
};

class CostToGo {
 public:
  /// Builds the grid and runs Dijkstra from `goal`. Throws std::invalid_argument for
  /// resolution <= 0 or margin < 0.
  static CostToGo compute(const MapQuery& map, const Eigen::Vector3d& position, const Eigen::Vector3d& goal,
                          const CostToGoOptions& options);

  /// Cost-to-go from p's cell to the goal (metres, weighted by the clearance preference: equal to
  /// the geodesic distance where every cell is at least `clearance` from obstacles); for a blocked or unreached cell, the best
  /// reached 8-neighbour plus the step to it; nullopt outside the grid or when no neighbour is
  /// reached.
  std::optional<double> at(const Eigen::Vector3d& p) const;

  /// The point `length` metres (along cell centres) down the optimistic shortest path from p,
  /// at p's height; nullopt when p has no cost-to-go.
  std::optional<Eigen::Vector3d> along_path(const Eigen::Vector3d& p, double length) const;

  bool blocked(const Eigen::Vector3d& p) const;
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  int n_blocked() const;

 private:
  int index(const Eigen::Vector3d& p) const;  // -1 outside
  Eigen::Vector2d centre(int i) const;
  int best_reached_neighbour(int i) const;  // -1 when none

  double res_ = 0.2;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();  // corner of cell (0, 0)
  int nx_ = 0, ny_ = 0;
  std::vector<char> blocked_;
  std::vector<double> cost_;  // +inf = unreached
  std::vector<int> parent_;   // next cell toward the goal, -1 at the goal / unreached
};

}  // namespace augplan::explore
