// explore_bench: time of one plan.local_explorer re-plan (goal selection + loco + checks) on a
// realistic partial map — four_rooms, 10 cm voxels, the TSDF/ESDF of a short camera sweep
// with the planning spheres of map.tsdf — and of the goal selection alone; then the same re-plan
// with uncertainty_scales 1 on a map whose depth carried Laplace scale b everywhere (the
// cautious view's cost), against the plain re-plan on that map. Prints medians.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

#include "augplan/explore/local_explorer.hpp"
#include "augplan/maps/tsdf_esdf_mapper.hpp"
#include "augplan/sim/layout.hpp"
#include "augplan/sim/renderer.hpp"
#include "augplan/sim/sim_world.hpp"

using namespace augplan;
using Clock = std::chrono::steady_clock;

namespace {

constexpr double kPi = 3.14159265358979323846;

/// Camera optical frame of a level body at `p` with heading `yaw` (as sim.mav's mount, pitch 0).
Eigen::Isometry3d camera_pose(const Eigen::Vector3d& p, double yaw) {
  Eigen::Matrix3d R0;
  R0.col(0) = Eigen::Vector3d(0, -1, 0);
  R0.col(1) = Eigen::Vector3d(0, 0, -1);
  R0.col(2) = Eigen::Vector3d(1, 0, 0);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * R0;
  T.translation() = p;
  return T;
}

struct Stats {
  double median, p90, max;
};
Stats stats(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return {v[v.size() / 2], v[std::min(v.size() - 1, v.size() * 9 / 10)], v.back()};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("plan.local_explorer re-plan timing on a partial four_rooms map");
  int repeats = 50;
  double voxel = 0.10;
  app.add_option("--repeats", repeats, "re-plans timed")->check(CLI::PositiveNumber);
  app.add_option("--voxel", voxel, "voxel size (m)")->check(CLI::PositiveNumber);
  double scale = 0.1;
  app.add_option("--scale", scale, "Laplace scale b of every pixel of the uncertain map (m)")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);

  // The partial map: in room A (x, y < 0) a 120 degree sweep while walking 0.8 m, then 4 frames
  // looking ahead (+x, toward the doorway into room B) while walking 0.6 m more; 320 x 240
  // frames, planning spheres as in the online pipeline.
  sim::SimWorld world(sim::load_world_scene("four_rooms", 0));
  maps::MapperConfig mc;
  mc.voxel_size = voxel;
  mc.truncation = 3 * voxel;
  mc.clearing_distance = mc.max_ray_length;
  mc.clear_sphere_radius = 1.0;
  maps::TsdfEsdfMapper mapper(mc), uncertain_mapper(mc);
  const sim::CameraModel cam = sim::CameraModel::from_hfov(320, 240, 69.4);
  sim::RenderOutput frame;
  const Eigen::Vector3d start(-4.0, -2.3, 1.2);
  int frames = 0;
  for (int k = 0; k <= 12; ++k) {
    const double yaw = k <= 8 ? kPi / 3 - k * (2 * kPi / 3) / 8 : 0.0;
    const Eigen::Vector3d p = start + Eigen::Vector3d(k <= 8 ? 0.1 * k : 0.8 + 0.15 * (k - 8), 0.0, 0.0);
    const Eigen::Isometry3d T = camera_pose(p, yaw);
    sim::render(world, cam, T, {}, frame);
    maps::DepthFrame f;
    f.depth = frame.depth.data();
    f.width = cam.width, f.height = cam.height;
    f.fx = cam.fx, f.fy = cam.fy, f.cx = cam.cx, f.cy = cam.cy;
    f.T_world_camera = T;
    mapper.integrate_depth(f);
    mapper.update_esdf(p);
    const std::vector<float> b(frame.depth.size(), static_cast<float>(scale));
    f.confidence = b.data();
    f.confidence_kind = maps::DepthFrame::ConfidenceKind::LaplaceScale;
    uncertain_mapper.integrate_depth(f);
    uncertain_mapper.update_esdf(p);
    ++frames;
  }
  const auto map = mapper.snapshot();
  const auto uncertain_map = uncertain_mapper.snapshot();

  // The vehicle at the end of the walk, flying +x at 0.8 m/s; the goal is in room B, behind the
  // doorway at (0, -2.5).
  VehicleState state;
  state.position = start + Eigen::Vector3d(1.4, 0.0, 0.0);
  state.velocity = Eigen::Vector3d(0.8, 0.0, 0.0);
  const Eigen::Vector3d goal(3.0, -2.5, 1.2);
  explore::ExplorerOptions opts;  // the stage's defaults
  opts.loco.collision_radius = 0.35;
  opts.selection.max_climb = 0.3;
  opts.selection.vfov = 54.8 * kPi / 180;

  std::vector<double> replan_ms, select_ms, plain_ms, cautious_ms;
  explore::ExplorerOptions cautious_opts = opts;
  cautious_opts.uncertainty_scales = 1.0;
  int uncertain = 0;
  std::map<std::string, int> outcomes;
  double candidates = 0, attempts = 0;
  for (int i = 0; i < repeats; ++i) {
    explore::LocalExplorer ex(opts, 1000 + i);
    const auto t0 = Clock::now();
    const auto r = ex.replan(*map, 0.0, state, goal, 0);
    replan_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    ++outcomes[explore::to_string(r.outcome)];
    candidates += r.n_candidates;
    attempts += r.attempts;
    Rng rng(1000 + i);
    const auto t1 = Clock::now();
    explore::select_goals(*map, state.position, goal, ex.options().selection, rng);
    select_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t1).count());
    // The same re-plan on the uncertain map, plain and through the cautious view.
    explore::LocalExplorer plain(opts, 1000 + i), cautious(cautious_opts, 1000 + i);
    const auto t2 = Clock::now();
    plain.replan(*uncertain_map, 0.0, state, goal, 0);
    const auto t3 = Clock::now();
    uncertain += cautious.replan(*uncertain_map, 0.0, state, goal, 0).uncertain ? 1 : 0;
    const auto t4 = Clock::now();
    plain_ms.push_back(std::chrono::duration<double, std::milli>(t3 - t2).count());
    cautious_ms.push_back(std::chrono::duration<double, std::milli>(t4 - t3).count());
  }

  std::printf("explore_bench: four_rooms, %d frames 320x240, voxel %.3f m, %zu snapshot blocks, %d re-plans\n",
              frames, voxel, map->block_count(), repeats);
  std::printf("mean candidates %.1f, mean loco attempts %.2f, outcomes:", candidates / repeats, attempts / repeats);
  for (const auto& [k, n] : outcomes) std::printf(" %s=%d", k.c_str(), n);
  std::printf("\n%-28s %10s %10s %10s\n", "step", "median ms", "p90 ms", "max ms");
  const Stats a = stats(replan_ms), b = stats(select_ms), c = stats(plain_ms), d = stats(cautious_ms);
  std::printf("%-28s %10.2f %10.2f %10.2f\n", "replan (select+loco+check)", a.median, a.p90, a.max);
  std::printf("%-28s %10.2f %10.2f %10.2f\n", "goal selection only", b.median, b.p90, b.max);
  std::printf("map with b = %.3f m everywhere (%d of %d cautious re-plans sent uncertain):\n", scale, uncertain, repeats);
  std::printf("%-28s %10.2f %10.2f %10.2f\n", "replan, uncertainty_scales 0", c.median, c.p90, c.max);
  std::printf("%-28s %10.2f %10.2f %10.2f\n", "replan, uncertainty_scales 1", d.median, d.p90, d.max);
  std::printf("ratio of medians (1 / 0): %.2f\n", d.median / c.median);
  return 0;
}
