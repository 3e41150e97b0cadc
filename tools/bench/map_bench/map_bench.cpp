// map_bench — TSDF integration and incremental ESDF on shared/data/box_room_320x240, one thread.
//
//   map_bench [--data DIR] [--frames N] [--voxels 0.05,0.10] [--sphere R] [--online]
//
// Prints, per voxel size: median TSDF ms/frame, TSDF RMSE in the truncation band vs the exact
// SDF, median incremental ESDF ms/frame (updated after every frame), ESDF RMSE vs the exact
// distance, bytes per allocated voxel and peak RSS, each with incidence_correction off, both and
// free_side (in-band distances to the tangent plane). --online: both backends with the online
// study's map settings, the whole per-frame map update of each and their ratio.
#ifdef AUGPLAN_WITH_OCTOMAP
#include "augplan/maps_octomap/octomap_mapper.hpp"
#endif
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "augplan/maps/tsdf_esdf_mapper.hpp"

using namespace augplan::maps;

namespace {

struct Box {
  Eigen::Vector3d lo, hi;
};

double box_sdf(const Box& b, const Eigen::Vector3d& p) {  // > 0 outside the box
  const Eigen::Vector3d c = (b.lo + b.hi) / 2, h = (b.hi - b.lo) / 2;
  const Eigen::Vector3d q = (p - c).cwiseAbs() - h;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

// Exact signed distance of the box_room scene (README): positive in free space.
double scene_sdf(const Eigen::Vector3d& p) {
  static const Box room{{-4, -3, 0}, {4, 3, 3}};
  static const Box boxes[3] = {{{1.5, -0.5, 0}, {2.5, 0.5, 1.2}},
                               {{-2.5, 1.0, 0}, {-1.8, 2.2, 2.0}},
                               {{-0.6, -2.4, 0.8}, {0.4, -1.9, 1.6}}};
  double d = -box_sdf(room, p);
  for (const Box& b : boxes) d = std::min(d, box_sdf(b, p));
  return d;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

struct Frame {
  std::vector<float> depth;
  Eigen::Isometry3d T;
};

std::vector<Frame> load(const std::string& dir, int n) {
  std::ifstream poses(dir + "/poses_T_G_C.txt");
  if (!poses) throw std::runtime_error(dir + "/poses_T_G_C.txt: cannot open");
  std::vector<Frame> frames;
  for (int k = 0; k < n; ++k) {
    Frame f;
    f.T = Eigen::Isometry3d::Identity();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c)
        if (!(poses >> f.T.matrix()(r, c))) return frames;
    char name[64];
    std::snprintf(name, sizeof name, "/depth_%04d.f32", k);
    std::ifstream in(dir + name, std::ios::binary);
    if (!in) throw std::runtime_error(dir + name + ": cannot open");
    f.depth.resize(320 * 240);
    in.read(reinterpret_cast<char*>(f.depth.data()), f.depth.size() * sizeof(float));
    if (!in) throw std::runtime_error(dir + name + ": truncated");
    frames.push_back(std::move(f));
  }
  return frames;
}

// The TSDF mapper's view of a frame (box_room's camera: 320x240, f = 262.5 px).
DepthFrame depth_frame(const Frame& fr) {
  DepthFrame f;
  f.depth = fr.depth.data();
  f.width = 320, f.height = 240;
  f.fx = f.fy = 262.5, f.cx = 159.5, f.cy = 119.5;
  f.T_world_camera = fr.T;
  return f;
}

const char* name(IncidenceCorrection i) {
  return i == IncidenceCorrection::Off ? "off" : i == IncidenceCorrection::Both ? "both" : "free_side";
}

void run(const std::vector<Frame>& frames, double voxel, double sphere, IncidenceCorrection incidence) {
  MapperConfig c;
  c.incidence_correction = incidence;
  c.voxel_size = voxel;
  c.truncation = 0.2;
  c.max_ray_length = 5.0;
  c.occupied_sphere_radius = sphere;
  TsdfEsdfMapper mapper(c);
  std::vector<double> t_tsdf, t_esdf;
  for (const Frame& fr : frames) {
    const DepthFrame f = depth_frame(fr);
    t_tsdf.push_back(mapper.integrate_depth(f).ms);
    t_esdf.push_back(mapper.update_esdf(fr.T.translation()).ms);
  }
  auto snap = mapper.snapshot();
  // Accuracy over every allocated voxel.
  double se_t = 0, se_e = 0;
  std::size_t n_t = 0, n_e = 0, observed = 0;
  const double band = c.truncation, max_d = c.esdf_max_distance;
  for (const auto& [b, p] : snap->blocks()) {
    if (!p.tsdf) continue;
    for (int i = 0; i < kVoxelsPerBlock; ++i) {
      const int x = i % 8, y = (i / 8) % 8, z = i / 64;
      const Eigen::Vector3d centre = (Eigen::Vector3d(b.x * 8 + x, b.y * 8 + y, b.z * 8 + z) + Eigen::Vector3d::Constant(0.5)) * voxel;
      const TsdfVoxel& v = p.tsdf->voxels[i];
      if (v.weight < c.min_weight) continue;
      ++observed;
      const double exact = scene_sdf(centre);
      if (std::abs(exact) < band) {
        se_t += (v.distance - exact) * (v.distance - exact);
        ++n_t;
      }
      if (p.esdf && (p.esdf->flags[i] & kEsdfObserved) && exact > 0 && !(p.esdf->flags[i] & kEsdfHallucinated)) {
        const double e = p.esdf->distance[i] - std::min(exact, max_d);
        se_e += e * e;
        ++n_e;
      }
    }
  }
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  const double bytes_per_voxel = double(mapper.voxel_bytes() + snap->block_count() * 96) /
                                 (double(mapper.tsdf_block_count()) * kVoxelsPerBlock);
  std::printf("%6.2f  %9s  %7.2f  %9.4f  %7.2f  %9.4f  %7zu  %9zu  %6.1f  %8.1f\n", voxel, name(incidence), median(t_tsdf),
              std::sqrt(se_t / std::max<std::size_t>(1, n_t)), median(t_esdf), std::sqrt(se_e / std::max<std::size_t>(1, n_e)),
              mapper.tsdf_block_count(), observed, bytes_per_voxel, ru.ru_maxrss / 1024.0);
}

#ifdef AUGPLAN_WITH_OCTOMAP
// The OctoMap backend on the same frames, for the side-by-side table.
void run_octomap(const std::vector<Frame>& frames, double voxel, bool discretize) {
  augplan::maps_octomap::OctomapParams p;
  p.resolution = voxel;
  p.max_range = 5.0;
  p.discretize = discretize;
  p.unknown_is_occupied = false;  // distance to measured obstacles, like the ESDF
  augplan::maps_octomap::OctomapMapper mapper(p);
  augplan::CameraInfo info;
  info.width = 320, info.height = 240, info.fx = info.fy = 262.5, info.cx = 159.5, info.cy = 119.5;
  std::vector<double> t_insert, t_edt;
  for (const Frame& fr : frames) {
    augplan::Image<float> depth(320, 240);
    std::copy(fr.depth.begin(), fr.depth.end(), depth.data());
    t_insert.push_back(mapper.integrate_depth(depth, info, fr.T).insert_ms);
    t_edt.push_back(mapper.update_edt());
  }
  auto snap = mapper.snapshot();
  double se = 0;
  std::size_t n = 0;
  for (double x = -4 + voxel / 2; x < 4; x += voxel)
    for (double y = -3 + voxel / 2; y < 3; y += voxel)
      for (double z = voxel / 2; z < 3; z += voxel) {
        const Eigen::Vector3d q(x, y, z);
        if (snap->state(q) != augplan::VoxelState::Free) continue;
        const double exact = scene_sdf(q);
        if (exact <= 0) continue;
        if (auto d = snap->distance(q)) {
          const double e = d->distance - std::min(exact, p.max_distance);
          se += e * e;
          ++n;
        }
      }
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  std::printf("%6.2f  %10s  %9.2f  %7.2f  %9.4f  %9zu  %8.1f\n", voxel, discretize ? "yes" : "no", median(t_insert),
              median(t_edt), std::sqrt(se / std::max<std::size_t>(1, n)), mapper.num_nodes(), ru.ru_maxrss / 1024.0);
}
#endif

#ifdef AUGPLAN_WITH_OCTOMAP
// Both backends with the online study's map settings (configs/maps/online/{tsdf,octomap}.yaml:
// occupied sphere 3 m, clear sphere 1 m, rays clear up to 5 m, the TSDF's ESDF band 0.2 m, OctoMap
// lazy and with distances in known space only), the camera as the robot: the per-frame cost of
// each backend's whole map update (integration + distance field + snapshot) and their ratio.
void run_online(const std::vector<Frame>& frames, double voxel) {
  MapperConfig c;
  c.voxel_size = voxel;
  c.truncation = 3.0 * voxel;
  c.max_ray_length = 5.0;
  c.clearing_distance = 5.0;
  c.occupied_sphere_radius = 3.0;
  c.clear_sphere_radius = 1.0;
  c.esdf_min_distance = 0.2;
  TsdfEsdfMapper tsdf(c);
  augplan::maps_octomap::OctomapParams p;
  p.resolution = voxel;
  p.max_range = 5.0;
  p.max_distance = 2.0;
  p.unknown_is_occupied = false;
  p.occupied_sphere_radius = 3.0;
  p.clear_sphere_radius = 1.0;
  p.lazy_eval = true;
  p.distance_through_unknown = false;
  augplan::maps_octomap::OctomapMapper octo(p);
  augplan::CameraInfo info;
  info.width = 320, info.height = 240, info.fx = info.fy = 262.5, info.cx = 159.5, info.cy = 119.5;
  using Clock = std::chrono::steady_clock;
  const auto ms = [](Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); };
  std::vector<double> t_tsdf, t_octo, ratio;
  for (const Frame& fr : frames) {
    const DepthFrame f = depth_frame(fr);
    auto t0 = Clock::now();
    tsdf.integrate_depth(f);
    tsdf.update_esdf(fr.T.translation());
    auto ts = tsdf.snapshot();
    t_tsdf.push_back(ms(t0));
    augplan::Image<float> depth(320, 240);
    std::copy(fr.depth.begin(), fr.depth.end(), depth.data());
    t0 = Clock::now();
    octo.integrate_depth(depth, info, fr.T);
    octo.apply_clear_sphere(fr.T.translation());
    octo.apply_occupied_sphere(fr.T.translation());
    octo.update_edt();
    auto os = octo.snapshot();
    t_octo.push_back(ms(t0));
    ratio.push_back(t_octo.back() / t_tsdf.back());
  }
  std::printf("%6.2f  %9.2f  %12.2f  %8.2f  %14.2f\n", voxel, median(t_tsdf), median(t_octo), median(t_octo) / median(t_tsdf),
              median(ratio));
}
#endif

}  // namespace

int main(int argc, char** argv) {
  std::string dir = AUGPLAN_SHARED_DATA "/box_room_320x240";
  int n = 100;
  std::vector<double> voxels = {0.05, 0.10};
  double sphere = 0.0;
  bool online = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) throw std::runtime_error(a + ": missing value");
      return argv[++i];
    };
    if (a == "--data") dir = next();
    else if (a == "--frames") n = std::stoi(next());
    else if (a == "--sphere") sphere = std::stod(next());
    else if (a == "--online") online = true;
    else if (a == "--voxels") {
      voxels.clear();
      std::stringstream ss(next());
      for (std::string t; std::getline(ss, t, ',');) voxels.push_back(std::stod(t));
    } else {
      std::cerr << "usage: map_bench [--data DIR] [--frames N] [--voxels 0.05,0.10] [--sphere R] [--online]\n";
      return 2;
    }
  }
  try {
    const auto frames = load(dir, n);
#ifdef AUGPLAN_WITH_OCTOMAP
    if (online) {
      std::printf("box_room_320x240, %zu frames, both backends with the online study's map settings, 1 thread\n"
                  "(ms per frame: integration + distance field + snapshot; medians over frames)\n",
                  frames.size());
      std::printf(" voxel    tsdf_ms    octomap_ms     ratio  median_of_ratios\n");
      for (double v : voxels) run_online(frames, v);
      return 0;
    }
#endif
    std::printf("box_room_320x240, %zu frames, truncation 0.2 m, max ray 5 m, ESDF every frame, occupied sphere %.1f m, 1 thread\n",
                frames.size(), sphere);
    std::printf(" voxel  incidence  tsdf_ms  tsdf_rmse  esdf_ms  esdf_rmse   blocks  observed  B/voxel  rss_MiB\n");
    for (double v : voxels)
      for (auto incidence : {IncidenceCorrection::Off, IncidenceCorrection::Both, IncidenceCorrection::FreeSide})
        run(frames, v, sphere, incidence);
#ifdef AUGPLAN_WITH_OCTOMAP
    std::printf("\nOctoMap on the same frames (insertPointCloud, 5 m range; incremental EDT updated every frame)\n");
    std::printf(" voxel  discretize  insert_ms   edt_ms   edt_rmse      nodes   rss_MiB\n");
    for (double v : voxels)
      for (bool d : {false, true}) run_octomap(frames, v, d);
#endif
  } catch (const std::exception& e) {
    std::cerr << "map_bench: " << e.what() << "\n";
    return 1;
  }
}
