// rrt_bench — RRT* (plan_rrt_star) in four_rooms from the centre of room A to room D (two
// doorways), over seeds, per iteration budget; one thread.
//
//   rrt_bench [--seeds N] [--radius R] [--budgets 2000,5000,20000] [--map FILE.apmap]
//
// Prints, per map and budget: success rate, median planning ms, median tree vertices, median
// path length. "ground truth" plans on the world's exact signed distance (a MapQuery adaptor);
// --map adds a saved TSDF/ESDF map (pipelines/drafts/four_rooms_map.yaml writes one).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "augplan/maps/map_io.hpp"
#include "augplan/rrt/rrt_star_planner.hpp"
#include "augplan/sim/layout.hpp"
#include "augplan/sim/sim_world.hpp"

using namespace augplan;

namespace {

/// The world's exact geometry as a fully known map.
class WorldSdfMap final : public MapQuery {
 public:
  explicit WorldSdfMap(const WorldModel& w) : world_(w) {}
  std::string backend() const override { return "world_sdf"; }
  double resolution() const override { return 0.1; }
  Eigen::AlignedBox3d bounds() const override { return world_.bounds(); }
  VoxelState state(const Eigen::Vector3d& p) const override {
    return world_.signed_distance(p) > 0 ? VoxelState::Free : VoxelState::Occupied;
  }
  std::optional<DistanceSample> distance(const Eigen::Vector3d& p) const override {
    DistanceSample s;
    s.distance = world_.signed_distance(p);
    return s;
  }

 private:
  const WorldModel& world_;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

void run(const char* name, const MapQuery& map, const std::vector<long>& budgets, int seeds, double radius) {
  const Eigen::Vector3d start(-2.5, -2.5, 1.4), goal(3.0, 2.5, 1.4);
  for (long budget : budgets) {
    std::vector<double> ms, vertices, length;
    int ok = 0;
    for (int s = 0; s < seeds; ++s) {
      rrt::RrtStarOptions o;
      o.collision_radius = radius;
      o.bounds = Eigen::AlignedBox3d(Eigen::Vector3d(-5, -5, 0.3), Eigen::Vector3d(5, 5, 2.7));
      o.max_iterations = budget;
      o.time_limit = 60;
      o.seed = static_cast<std::uint64_t>(s);
      const rrt::RrtStarResult r = rrt::plan_rrt_star(map, start, goal, o);
      ms.push_back(1e3 * r.planning_s);
      vertices.push_back(static_cast<double>(r.tree_vertices));
      if (r.status == PlanStatus::Success) {
        ++ok;
        length.push_back(r.path_length);
      }
    }
    std::printf("%-14s %8ld %6d %8.1f%% %10.1f %10.0f %10.2f\n", name, budget, seeds, 100.0 * ok / seeds, median(ms),
                median(vertices), median(length));
  }
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 10;
  double radius = 0.3;
  std::vector<long> budgets = {2000, 5000, 20000};
  std::string map_file;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--seeds") seeds = std::stoi(next());
    else if (a == "--radius") radius = std::stod(next());
    else if (a == "--map") map_file = next();
    else if (a == "--budgets") {
      budgets.clear();
      std::stringstream ss(next());
      for (std::string tok; std::getline(ss, tok, ',');) budgets.push_back(std::stol(tok));
    } else {
      std::fprintf(stderr, "usage: rrt_bench [--seeds N] [--radius R] [--budgets a,b,c] [--map FILE]\n");
      return 2;
    }
  }
  const sim::SimWorld world(sim::parse_layout(sim::builtin_layout_text("four_rooms"), "four_rooms", 0));
  const WorldSdfMap truth(world);
  std::printf("four_rooms, room A (-2.5,-2.5,1.4) -> room D (3.0,2.5,1.4), radius %.2f m, %d seeds\n", radius, seeds);
  std::printf("%-14s %8s %6s %9s %10s %10s %10s\n", "map", "budget", "seeds", "success", "median ms", "vertices",
              "length m");
  run("ground truth", truth, budgets, seeds, radius);
  if (!map_file.empty()) run("tsdf map", *maps::load_map(map_file), budgets, seeds, radius);
  return 0;
}
