// Ray-cast RGB-D rendering: one ray per pixel centre, z-depth, Lambert shading.
#include <algorithm>
#include <cmath>
#include <exception>
#include <thread>
#include <vector>

#include "augplan/sim/lambert_lights.hpp"
#include "augplan/sim/renderer.hpp"
#include "augplan/sim/sim_world.hpp"

namespace augplan::sim {
namespace {

void ensure(RenderOutput& out, int w, int h) {
  if (out.bgr.width() != w || out.bgr.height() != h || out.bgr.channels() != 3)
    out.bgr = Image<std::uint8_t>(w, h, 3);
  if (out.depth.width() != w || out.depth.height() != h) out.depth = Image<float>(w, h);
  if (out.material.width() != w || out.material.height() != h) out.material = Image<std::uint16_t>(w, h);
}

/// Rows [v0, v1) of a SimWorld through the batched Embree path.
void render_rows_sim(const SimWorld& world, const CameraModel& cam, const Eigen::Isometry3d& T,
                     double max_depth, int v0, int v1, RenderOutput& out) {
  const Scene& scene = world.scene();
  const LambertLights lights(scene);
  const Eigen::Matrix3f R = T.linear().cast<float>();
  const Eigen::Vector3f o = T.translation().cast<float>();
  const int w = cam.width;
  std::vector<SimWorld::BatchRay> rays(w);
  std::vector<SimWorld::BatchHit> hits(w);
  std::vector<float> xn(w);
  for (int u = 0; u < w; ++u) xn[u] = static_cast<float>((u - cam.cx) / cam.fx);
  for (int v = v0; v < v1; ++v) {
    const float yn = static_cast<float>((v - cam.cy) / cam.fy);
    // Directions have camera z = 1, so the hit distance t is the z-depth itself.
    const Eigen::Vector3f base = R.col(1) * yn + R.col(2);
    for (int u = 0; u < w; ++u) {
      const Eigen::Vector3f d = base + R.col(0) * xn[u];
      rays[u] = {o.x(), o.y(), o.z(), d.x(), d.y(), d.z(), static_cast<float>(max_depth)};
    }
    world.intersect(rays.data(), hits.data(), w, true);
    std::uint8_t* rgb = out.bgr.row(v);
    float* depth = out.depth.row(v);
    std::uint16_t* mat = out.material.row(v);
    for (int u = 0; u < w; ++u) {
      const SimWorld::BatchHit& h = hits[u];
      if (h.object == SimWorld::kNoObject) {
        rgb[3 * u] = rgb[3 * u + 1] = rgb[3 * u + 2] = 0;
        depth[u] = 0.f;
        mat[u] = 0;
        continue;
      }
      const Eigen::Vector3d p = (o + h.t * Eigen::Vector3f(rays[u].dx, rays[u].dy, rays[u].dz)).cast<double>();
      const Eigen::Vector3d n(h.nx, h.ny, h.nz);
      const Bgr a = world.albedo(h.object, p, n);
      double I = lights.irradiance(p, n);
      I = std::min(I, 1.25);  // keep bright paint from saturating
      for (int k = 0; k < 3; ++k)
        rgb[3 * u + k] = static_cast<std::uint8_t>(std::min(255.0, a[k] * I + 0.5));
      depth[u] = h.t;
      mat[u] = static_cast<std::uint16_t>(scene.objects[h.object].material);
    }
  }
}

/// Rows [v0, v1) of any WorldModel, one raycast() per pixel, lit by a head light.
void render_rows_generic(const WorldModel& world, const CameraModel& cam, const Eigen::Isometry3d& T,
                         double max_depth, int v0, int v1, RenderOutput& out) {
  for (int v = v0; v < v1; ++v) {
    for (int u = 0; u < cam.width; ++u) {
      const Eigen::Vector3d dc((u - cam.cx) / cam.fx, (v - cam.cy) / cam.fy, 1.0);
      const double len = dc.norm();
      const Eigen::Vector3d d = T.linear() * (dc / len);
      const auto hit = world.raycast(T.translation(), d, max_depth * len);
      std::uint8_t* px = &out.bgr.at(u, v, 0);
      if (!hit) {
        px[0] = px[1] = px[2] = 0;
        out.depth.at(u, v) = 0.f;
        out.material.at(u, v) = 0;
        continue;
      }
      const double I = 0.35 + 0.65 * std::abs(hit->normal.dot(d));
      for (int k = 0; k < 3; ++k) px[k] = static_cast<std::uint8_t>(std::min(255.0, hit->albedo[k] * I + 0.5));
      out.depth.at(u, v) = static_cast<float>(hit->distance / len);
      out.material.at(u, v) = static_cast<std::uint16_t>(hit->material);
    }
  }
}

}  // namespace

CameraModel CameraModel::from_hfov(int width, int height, double hfov_deg) {
  CameraModel c;
  c.width = width;
  c.height = height;
  c.fx = c.fy = 0.5 * width / std::tan(0.5 * hfov_deg * 3.14159265358979323846 / 180.0);
  c.cx = 0.5 * (width - 1);
  c.cy = 0.5 * (height - 1);
  return c;
}

void render(const WorldModel& world, const CameraModel& camera, const Eigen::Isometry3d& T_world_camera,
            const RenderOptions& options, RenderOutput& out) {
  ensure(out, camera.width, camera.height);
  const auto* sim = dynamic_cast<const SimWorld*>(&world);
  auto rows = [&](int v0, int v1) {
    if (sim) render_rows_sim(*sim, camera, T_world_camera, options.max_depth, v0, v1, out);
    else render_rows_generic(world, camera, T_world_camera, options.max_depth, v0, v1, out);
  };
  const int threads = std::clamp(options.threads, 1, std::max(1, camera.height));
  if (threads == 1) {
    rows(0, camera.height);
    return;
  }
  // A ray the world refuses throws (SimWorld::intersect); an exception escaping a thread would
  // terminate the process, so each worker keeps its own and the first is rethrown here.
  std::vector<std::exception_ptr> errors(threads);
  auto guarded = [&](int k) {
    try {
      rows(k * camera.height / threads, (k + 1) * camera.height / threads);
    } catch (...) {
      errors[k] = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (int k = 1; k < threads; ++k) pool.emplace_back(guarded, k);
  guarded(0);
  for (auto& t : pool) t.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace augplan::sim
