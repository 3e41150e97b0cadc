// Timing of the sensor and motion models (Google Benchmark; not part of ctest).
//   build-*/bin/sensors_bench
#include <benchmark/benchmark.h>

#include "augplan/testing/box_room.hpp"
#include "kinect_noise_model.hpp"
#include "lidar_model.hpp"
#include "mav_model.hpp"
#include "rgbd_raw_model.hpp"

using namespace augplan;

namespace {

Image<float> scene_depth(int w, int h) {
  Image<float> d(w, h);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) d.at(u, v) = (u / 80 + v / 60) % 2 ? 1.5f + 0.002f * v : 4.0f + 0.001f * u;
  return d;
}

void BM_RgbdRaw640x480(benchmark::State& state) {
  const Image<float> depth = scene_depth(640, 480);
  Image<std::uint16_t> mat(640, 480);
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 640; ++u) mat.at(u, v) = static_cast<std::uint16_t>(1 + (u / 40) % 4);
  Image<std::uint8_t> bgr(640, 480, 3, 100);
  const bool with_rgb = state.range(0) != 0;
  sensors::RgbdRawParams p;
  Rng rng(1);
  for (auto _ : state) benchmark::DoNotOptimize(sensors::apply_rgbd_raw(depth, &mat, with_rgb ? &bgr : nullptr, p, rng));
}
BENCHMARK(BM_RgbdRaw640x480)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_KinectNoise640x480(benchmark::State& state) {
  const Image<float> depth = scene_depth(640, 480);
  sensors::KinectNoiseParams p;
  Rng rng(1);
  for (auto _ : state) benchmark::DoNotOptimize(sensors::apply_kinect_noise(depth, p, rng));
}
BENCHMARK(BM_KinectNoise640x480)->Unit(benchmark::kMillisecond);

void BM_LidarScanBoxWorld(benchmark::State& state) {
  testing::BoxRoom world(Eigen::AlignedBox3d(Eigen::Vector3d(-4, -3, 0), Eigen::Vector3d(4, 3, 3)));
  world.add_box({1.5, -0.5, 0}, {2.5, 0.5, 1.2});
  world.add_box({-2.5, 1.0, 0}, {-1.8, 2.2, 2.0});
  world.add_box({-0.6, -2.4, 0.8}, {0.4, -1.9, 1.6});
  sensors::LidarParams p;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0, 0, 1.4);
  Rng rng(1);
  for (auto _ : state) benchmark::DoNotOptimize(sensors::simulate_lidar(world, T, p, rng));
  state.SetItemsProcessed(state.iterations() * p.columns() * p.beams);
}
BENCHMARK(BM_LidarScanBoxWorld)->Unit(benchmark::kMillisecond);

void BM_MavStep(benchmark::State& state) {
  motion::MavSimulator mav(motion::MavParams{});
  auto tr = std::make_shared<Trajectory>();
  tr->status = PlanStatus::Success;
  PolynomialSegment s;
  s.duration = 1e6;
  s.coefficients = Eigen::MatrixXd::Random(3, 6) * 1e-3;
  tr->segments = {s};
  mav.set_trajectory(tr);
  double t = 0;
  for (auto _ : state) benchmark::DoNotOptimize(mav.step(t += 0.01));
}
BENCHMARK(BM_MavStep);

}  // namespace

BENCHMARK_MAIN();
