// augplan_octomap_bench — per-frame cost of the OctoMap backend on box_room_320x240, one thread:
// insertPointCloud at 5 and 10 cm (with and without discretize), incremental EDT update, snapshot
// (tree copy + copy-on-write view of the distance field), peak memory. Each configuration runs in its own
// process so that peak RSS is its own. Prints medians.
#include <octomap/OcTree.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "augplan/maps_octomap/depth_cloud.hpp"
#include "augplan/maps_octomap/octomap_mapper.hpp"

using namespace augplan;
using namespace augplan::maps_octomap;

namespace {

struct Frame {
  Image<float> depth;
  Eigen::Isometry3d T;
};

std::vector<Frame> load(const std::string& dir, int max_frames) {
  std::vector<Frame> out;
  std::ifstream poses(dir + "/poses_T_G_C.txt");
  for (int k = 0; k < max_frames; ++k) {
    double m[12];
    for (double& x : m) poses >> x;
    if (!poses) break;
    Frame f;
    f.T.setIdentity();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) f.T.linear()(r, c) = m[4 * r + c];
      f.T.translation()[r] = m[4 * r + 3];
    }
    char name[64];
    std::snprintf(name, sizeof name, "/depth_%04d.f32", k);
    f.depth = Image<float>(320, 240);
    std::ifstream in(dir + name, std::ios::binary);
    in.read(reinterpret_cast<char*>(f.depth.data()), static_cast<std::streamsize>(f.depth.size() * sizeof(float)));
    if (!in) break;
    out.push_back(std::move(f));
  }
  return out;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void run(const std::vector<Frame>& frames, double res, bool discretize, bool edt, int snapshot_every) {
  CameraInfo info;
  info.width = 320;
  info.height = 240;
  info.fx = info.fy = 262.5;
  info.cx = 159.5;
  info.cy = 119.5;
  OctomapParams p;
  p.resolution = res;
  p.max_range = 5.0;
  p.discretize = discretize;
  p.edt = edt;
  OctomapMapper mapper(p);
  std::vector<double> insert, edt_ms, snap_ms;
  double edt_first = 0.0;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const auto pts = depth_to_world_points(frames[k].depth, info, frames[k].T);
    insert.push_back(mapper.integrate_points(pts, frames[k].T.translation()).insert_ms);
    if (edt) {
      const double e = mapper.update_edt();
      if (k == 0)
        edt_first = e;
      else
        edt_ms.push_back(e);
    }
    if (snapshot_every > 0 && (k + 1) % snapshot_every == 0) {
      const auto t0 = std::chrono::steady_clock::now();
      auto s = mapper.snapshot();
      snap_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
  }
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  std::printf("%5.0f cm | %-10s | %10.1f | %8.1f | %10.1f | %8.1f | %9zu | %8.1f | %9.1f\n", res * 100,
              discretize ? "yes" : "no", median(insert), edt ? median(edt_ms) : 0.0, edt ? edt_first : 0.0,
              median(snap_ms), mapper.num_nodes(), mapper.memory_mb(), ru.ru_maxrss / 1024.0);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"OctoMap backend benchmark on box_room_320x240 (one thread, medians over frames)"};
  std::string dir = std::string(AUGPLAN_SHARED_DATA) + "/box_room_320x240";
  int frames_n = 100, snapshot_every = 1;
  bool no_edt = false;
  std::vector<double> resolutions{0.05, 0.10};
  app.add_option("--data", dir, "box_room_320x240 folder");
  app.add_option("--frames", frames_n, "frames to integrate (at most 100)");
  app.add_option("--resolution", resolutions, "voxel sizes (m)");
  app.add_option("--snapshot-every", snapshot_every, "take a snapshot every n frames (0: never)");
  app.add_flag("--no-edt", no_edt, "skip the distance field");
  CLI11_PARSE(app, argc, argv);

  const auto frames = load(dir, frames_n);
  if (frames.empty()) {
    std::fprintf(stderr, "no frames found in %s (expected depth_NNNN.f32 and poses_T_G_C.txt)\n", dir.c_str());
    return 1;
  }
  std::printf("OctoMap %s backend, %zu frames 320x240, max range 5 m, EDT max distance 2 m, 1 thread\n", "1.9.7",
              frames.size());
  std::printf("  res    | discretize | insert ms  | edt ms   | edt 1st ms | snap ms  | nodes     | map MB   | peak RSS MB\n");
  for (double res : resolutions)
    for (bool disc : {false, true}) {
      std::fflush(stdout);  // the child must not inherit (and print) buffered output
      const pid_t pid = fork();
      if (pid == 0) {
        run(frames, res, disc, !no_edt, snapshot_every);
        _exit(0);
      }
      int status = 0;
      waitpid(pid, &status, 0);
      if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) std::fprintf(stderr, "configuration failed\n");
    }
  std::printf("medians over frames; 'edt ms' excludes the first frame (initialisation, 'edt 1st'); 'snap ms' = "
              "copy-on-write view of the distance field (no tree copy); map MB = OcTree::memoryUsage + EDT chunks.\n");
  return 0;
}
