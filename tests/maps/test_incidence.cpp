// map.tsdf incidence_correction: in-band distances become distances to the surface's tangent
// plane (cosine of the incidence angle from the depth image's normals) instead of the longer
// distance along an oblique ray.
#include <catch2/catch.hpp>
#include <cmath>
#include <optional>

#include "augplan/maps/map_snapshot.hpp"
#include "augplan/maps/tsdf_esdf_mapper.hpp"
#include "scenes.hpp"

using namespace augplan::maps;
using namespace maps_test;

namespace {

MapperConfig with(IncidenceCorrection correct) {
  MapperConfig c = config(0.1);  // truncation 0.3 m
  c.incidence_correction = correct;
  return c;
}

/// TSDF RMSE against the exact SDF over observed voxels within the truncation of a surface.
double tsdf_rmse(const MapSnapshot& m, const Sdf& sdf) {
  double se = 0;
  std::size_t n = 0;
  for (const auto& [b, p] : m.blocks()) {
    if (!p.tsdf) continue;
    for (int i = 0; i < kVoxelsPerBlock; ++i) {
      const Eigen::Vector3d c = centre(b.x * 8 + i % 8, b.y * 8 + (i / 8) % 8, b.z * 8 + i / 64, 0.1);
      const double exact = sdf(c);
      const TsdfVoxel& v = p.tsdf->voxels[i];
      if (v.weight < m.info().min_weight || std::abs(exact) >= 0.3) continue;
      se += std::pow(v.distance - exact, 2);
      ++n;
    }
  }
  REQUIRE(n > 1000);
  return std::sqrt(se / n);
}

}  // namespace

TEST_CASE("incidence_correction: a wall seen at 55 deg gets its perpendicular distance, not the one along the ray",
          "[maps][incidence]") {
  const Camera cam;
  const double yaw = 55.0 * M_PI / 180.0;
  const Eigen::Isometry3d T = look({0, -1.8, 1.2}, yaw, 0.0);  // the optical axis meets the wall x = 2 at 55 deg
  const auto depth = render(room_sdf, cam, T);
  const Eigen::Vector3d probe(1.85, 0.85, 1.25);  // a voxel centre 0.15 m in front of the wall
  const Eigen::Vector3d ray = (probe - T.translation()).normalized();
  const double along_ray = 0.15 / ray.x();         // its distance to the wall along its ray (0.26 m)
  struct Probe {
    double front, behind;         // TSDF 0.15 m in front of the wall and 0.05 m behind it
    std::optional<float> esdf;    // ESDF 0.35 m in front of it
  };
  auto tsdf_at = [&](IncidenceCorrection correct) {
    TsdfEsdfMapper m(with(correct));
    m.integrate_depth(frame(depth, cam, T));
    m.update_esdf(std::nullopt);
    const auto s = m.snapshot();
    const TsdfVoxel* v = s->tsdf_voxel(18, 8, 12);
    const TsdfVoxel* w = s->tsdf_voxel(20, 8, 12);
    REQUIRE(v);
    REQUIRE(w);
    return Probe{v->distance, w->distance, s->esdf_value(16, 8, 12)};
  };
  const auto [projective, behind_projective, esdf_projective] = tsdf_at(IncidenceCorrection::Off);
  const auto [corrected, behind_corrected, esdf_corrected] = tsdf_at(IncidenceCorrection::Both);
  const auto [free_side, behind_free_side, esdf_free_side] = tsdf_at(IncidenceCorrection::FreeSide);
  INFO("along the ray " << along_ray << ", projective " << projective << ", corrected " << corrected);
  CHECK(along_ray == Approx(0.262).margin(0.005));
  CHECK(projective == Approx(along_ray).margin(0.02));  // nearest pixel, not the exact ray
  CHECK(corrected == Approx(0.15).margin(0.01));
  // The ESDF seeded from those values: 0.35 m is the truth 0.35 m from the wall.
  REQUIRE(esdf_projective);
  REQUIRE(esdf_corrected);
  INFO("ESDF 0.35 m from the wall: projective " << *esdf_projective << ", corrected " << *esdf_corrected);
  CHECK(*esdf_projective > 0.40);
  CHECK(*esdf_corrected == Approx(0.35).margin(0.03));
  // Behind the wall (0.05 m inside it, about 0.09 m along the ray): scaled with both, projective
  // with free_side, which corrects only the side the planner reads.
  INFO("behind: projective " << behind_projective << ", both " << behind_corrected << ", free_side " << behind_free_side);
  CHECK(behind_projective == Approx(-0.05 / ray.x()).margin(0.02));
  CHECK(behind_corrected == Approx(-0.05).margin(0.015));
  CHECK(behind_free_side == behind_projective);
  CHECK(free_side == corrected);
  REQUIRE(esdf_free_side);
  CHECK(*esdf_free_side == *esdf_corrected);
}

TEST_CASE("incidence_correction: the TSDF of analytic scenes seen from a loop comes closer to the exact SDF",
          "[maps][incidence]") {
  for (const Sdf& sdf : {Sdf(room_sdf), Sdf(sphere_scene), Sdf(cylinder_scene)}) {
    double rmse[3];
    const IncidenceCorrection modes[3] = {IncidenceCorrection::Off, IncidenceCorrection::Both,
                                          IncidenceCorrection::FreeSide};
    for (int k = 0; k < 3; ++k) {
      TsdfEsdfMapper m(with(modes[k]));
      const Camera cam;
      for (const auto& T : loop_poses(8)) m.integrate_depth(frame(render(sdf, cam, T), cam, T));
      rmse[k] = tsdf_rmse(*m.snapshot(), sdf);
    }
    INFO("TSDF RMSE projective " << rmse[0] << ", both " << rmse[1] << ", free_side " << rmse[2]);
    // Depth edges (the sphere's and the cylinder's silhouettes) use one-sided differences: no
    // worse than projective there either.
    CHECK(rmse[1] < 0.8 * rmse[0]);
    CHECK(rmse[2] < 0.9 * rmse[0]);
  }
}

TEST_CASE("incidence_correction: bad stencil or cosine clamp is refused by name", "[maps][incidence]") {
  MapperConfig c = with(IncidenceCorrection::Both);
  c.incidence_step = 0;
  CHECK_THROWS_WITH(c.validate(), Catch::Contains("incidence_step"));
  c = with(IncidenceCorrection::Both);
  c.incidence_min_cosine = 0.0;
  CHECK_THROWS_WITH(c.validate(), Catch::Contains("incidence_min_cosine"));
}
