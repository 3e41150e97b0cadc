// The RGB-D renderer: exact depth, frame conventions, determinism, textures, labels, and the
// packed Lambert shading against the plain loop.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

#include "augplan/messages.hpp"
#include "augplan/rng.hpp"
#include "augplan/sim/lambert_lights.hpp"
#include "augplan/sim/layout.hpp"
#include "augplan/sim/renderer.hpp"
#include "augplan/sim/sim_world.hpp"
#include "augplan/testing/half_space_world.hpp"

using namespace augplan;
using namespace augplan::sim;
using Eigen::Vector3d;

namespace {

/// Camera at `position` looking along world +x, level: optical x = world -y, y = world -z.
Eigen::Isometry3d looking_along_x(const Vector3d& position) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = Vector3d(0, -1, 0);
  T.linear().col(1) = Vector3d(0, 0, -1);
  T.linear().col(2) = Vector3d(1, 0, 0);
  T.translation() = position;
  return T;
}

SimWorld world_of(std::vector<Object> objects) {
  Scene s;
  s.objects = std::move(objects);
  s.lights.push_back({{0, 0, 3}, 0.6, 6.0});
  return SimWorld(std::move(s));
}

/// A world that is not a SimWorld: the plane x = 2.5 (checks the generic render path).
testing::HalfSpaceWorld plane_world() {
  return testing::HalfSpaceWorld(2.5, {Vector3d(2.5, -100, -100), Vector3d(2.6, 100, 100)}, Material::Specular, "plane");
}

}  // namespace

TEST_CASE("depth of a fronto-parallel wall is exact to 1 mm at every pixel", "[sim][render]") {
  const SimWorld w = world_of({make_box({3.5, 0, 1.5}, {1, 40, 40})});  // face at x = 3
  const CameraModel cam = CameraModel::from_hfov(320, 240, 69.4);
  RenderOutput out;
  render(w, cam, looking_along_x({0, 0, 1.5}), {}, out);
  REQUIRE(out.depth.width() == 320);
  REQUIRE(out.depth.height() == 240);
  double max_err = 0;
  for (float d : out.depth.storage()) max_err = std::max(max_err, std::abs(d - 3.0));
  CHECK(max_err < 1e-3);
  CHECK(max_err < 1e-5);  // in fact float-exact
  // Intrinsics of the default (D415-like) camera.
  CHECK(cam.fx == Approx(160.0 / std::tan(34.7 * M_PI / 180.0)));
  CHECK(cam.fy == cam.fx);
  CHECK(cam.cx == 159.5);
  CHECK(cam.cy == 119.5);
}

TEST_CASE("a box appears where the pinhole model projects it (x right, y down, z forward)", "[sim][render]") {
  // Box face at x = 3 spanning world y in [-0.2, 0.6] (camera left is +y) and z in [1.5, 2.1];
  // a wall behind at x = 6. The camera is at height 1.5.
  const SimWorld w = world_of({make_box({3.5, 0.2, 1.8}, {1.0, 0.8, 0.6}), make_box({6.5, 0, 1.5}, {1, 40, 40})});
  CameraModel cam;
  cam.width = 640;
  cam.height = 480;
  cam.fx = 500;
  cam.fy = 450;
  cam.cx = 300.0;
  cam.cy = 250.0;
  const Eigen::Isometry3d T = looking_along_x({0, 0, 1.5});
  RenderOutput out;
  render(w, cam, T, {}, out);
  CameraInfo info;
  info.fx = cam.fx, info.fy = cam.fy, info.cx = cam.cx, info.cy = cam.cy;
  // Corners of the box face projected with CameraInfo: world +y -> image left, +z -> image up.
  const auto top_left = info.project(T.inverse() * Vector3d(3, 0.6, 2.1));
  const auto bottom_right = info.project(T.inverse() * Vector3d(3, -0.2, 1.5));
  CHECK(top_left.x() == Approx(300 - 500 * 0.6 / 3));
  CHECK(top_left.y() == Approx(250 - 450 * 0.6 / 3));
  CHECK(bottom_right.x() == Approx(300 + 500 * 0.2 / 3));
  CHECK(bottom_right.y() == Approx(250.0));
  int checked = 0, wrong = 0;
  for (int v = 0; v < cam.height; ++v)
    for (int u = 0; u < cam.width; ++u) {
      const bool in_u = u > top_left.x() + 0.5 && u < bottom_right.x() - 0.5;
      const bool in_v = v > top_left.y() + 0.5 && v < bottom_right.y() - 0.5;
      const bool out_u = u < top_left.x() - 0.5 || u > bottom_right.x() + 0.5;
      const bool out_v = v < top_left.y() - 0.5 || v > bottom_right.y() + 0.5;
      if (!(in_u && in_v) && !(out_u || out_v)) continue;  // within half a pixel of an edge
      const double expect = in_u && in_v ? 3.0 : 6.0;
      ++checked;
      if (std::abs(out.depth.at(u, v) - expect) > 1e-3) ++wrong;
    }
  CHECK(checked > 300000);
  CHECK(wrong == 0);
  // Back-projecting a pixel of the box at its depth lands on the box face.
  const Vector3d p = T * info.back_project(320, 200, out.depth.at(320, 200));
  CHECK(p.x() == Approx(3.0).margin(1e-4));
  CHECK(p.y() == Approx(-(320 - 300) / 500.0 * 3.0).margin(1e-4));
  CHECK(p.z() == Approx(1.5 + (250 - 200) / 450.0 * 3.0).margin(1e-4));
}

TEST_CASE("z-depth of a tilted view of the floor matches the plane equation", "[sim][render]") {
  const SimWorld w = world_of({make_box({0, 0, -0.5}, {100, 100, 1})});  // floor top at z = 0
  const CameraModel cam = CameraModel::from_hfov(160, 120, 60);
  // Look down 30 degrees from 2 m height.
  Eigen::Isometry3d T = looking_along_x({0, 0, 2});
  T.linear() = Eigen::AngleAxisd(30 * M_PI / 180, Vector3d::UnitY()).toRotationMatrix() * T.linear();
  RenderOutput out;
  render(w, cam, T, {}, out);
  double max_err = 0;
  int hits = 0;
  for (int v = 0; v < cam.height; ++v)
    for (int u = 0; u < cam.width; ++u) {
      const Vector3d d = T.linear() * Vector3d((u - cam.cx) / cam.fx, (v - cam.cy) / cam.fy, 1.0);
      if (d.z() >= -1e-3) continue;
      const double z = 2.0 / -d.z();  // ray parameter with camera-z = 1 is the z-depth
      if (z > 40) continue;
      ++hits;
      max_err = std::max(max_err, std::abs(out.depth.at(u, v) - z) / z);
    }
  CHECK(hits > 15000);
  CHECK(max_err < 1e-5);
}

TEST_CASE("rendering is deterministic and independent of the thread count", "[sim][render]") {
  const SimWorld a(load_world_scene("four_rooms", 3));
  const SimWorld b(load_world_scene("four_rooms", 3));
  const CameraModel cam = CameraModel::from_hfov(320, 240, 69.4);
  Eigen::Isometry3d T = looking_along_x({-3.5, -2.0, 1.2});
  T.linear() = Eigen::AngleAxisd(0.4, Vector3d::UnitZ()).toRotationMatrix() * T.linear();
  RenderOutput r1, r2, r3;
  render(a, cam, T, {}, r1);
  RenderOptions two;
  two.threads = 2;
  render(b, cam, T, two, r2);
  render(a, cam, T, {}, r3);
  CHECK(r1.bgr == r2.bgr);
  CHECK(r1.depth == r2.depth);
  CHECK(r1.material == r2.material);
  CHECK(r1.bgr == r3.bgr);
  // Another seed is another room.
  const SimWorld c(load_world_scene("four_rooms", 4));
  RenderOutput r4;
  render(c, cam, T, {}, r4);
  CHECK_FALSE(r1.bgr == r4.bgr);
}

TEST_CASE("four_rooms frames: closed room, 640x480, textures with edges, material labels", "[sim][render]") {
  const SimWorld w(load_world_scene("four_rooms", 0));
  int textured = 0, textureless = 0;
  double grad_textured = 0, grad_textureless = 0;
  for (const auto& [size, yaw] : {std::pair{320, 0.0}, std::pair{640, 2.0}}) {
    const CameraModel cam = CameraModel::from_hfov(size, size * 3 / 4, 69.4);
    Eigen::Isometry3d T = looking_along_x({-3.0, -3.0, 1.3});
    T.linear() = Eigen::AngleAxisd(yaw, Vector3d::UnitZ()).toRotationMatrix() * T.linear();
    RenderOutput out;
    render(w, cam, T, {}, out);
    CHECK(out.bgr.width() == size);
    CHECK(out.bgr.channels() == 3);
    std::size_t valid = 0;
    for (float d : out.depth.storage()) valid += d > 0;
    CHECK(valid == out.depth.size());  // inside a closed room every ray hits
    for (int v = 0; v < cam.height; ++v)
      for (int u = 0; u + 1 < cam.width; ++u) {
        const auto m = out.material.at(u, v);
        if (m != out.material.at(u + 1, v) || std::abs(out.depth.at(u, v) - out.depth.at(u + 1, v)) > 0.01f) continue;
        const double g = std::abs(out.bgr.at(u, v, 1) - out.bgr.at(u + 1, v, 1));
        if (m == static_cast<int>(Material::Textured)) ++textured, grad_textured += g;
        if (m == static_cast<int>(Material::Textureless)) ++textureless, grad_textureless += g;
      }
  }
  REQUIRE(textured > 1000);
  REQUIRE(textureless > 1000);
  // Texture edges make neighbouring pixels differ several times more than on paint.
  CHECK(grad_textured / textured > 3.0 * grad_textureless / textureless);
}

TEST_CASE("material labels and max depth", "[sim][render]") {
  Object mirror = make_box({3.5, 0, 1.5}, {1, 1, 1});
  mirror.material = Material::Specular;
  const SimWorld w = world_of({mirror});
  const CameraModel cam = CameraModel::from_hfov(64, 48, 60);
  RenderOutput out;
  render(w, cam, looking_along_x({0, 0, 1.5}), {}, out);
  CHECK(out.material.at(32, 24) == static_cast<int>(Material::Specular));
  CHECK(out.material.at(0, 0) == 0);  // sky: no surface
  CHECK(out.depth.at(0, 0) == 0.f);
  CHECK(out.bgr.at(0, 0, 0) == 0);
  RenderOptions near;
  near.max_depth = 2.5;
  render(w, cam, looking_along_x({0, 0, 1.5}), near, out);
  CHECK(out.depth.at(32, 24) == 0.f);
}

TEST_CASE("any WorldModel renders through raycast()", "[sim][render]") {
  const testing::HalfSpaceWorld w = plane_world();
  const CameraModel cam = CameraModel::from_hfov(80, 60, 69.4);
  RenderOutput out;
  render(w, cam, looking_along_x({0, 0, 1}), {}, out);
  double max_err = 0;
  for (float d : out.depth.storage()) max_err = std::max(max_err, std::abs(d - 2.5));
  CHECK(max_err < 1e-6);
  CHECK(out.material.at(40, 30) == static_cast<int>(Material::Specular));
}

TEST_CASE("packed Lambert shading has the plain loop's bits, lights behind and at the point included", "[sim][render]") {
  Rng rng(5);
  int lit = 0, behind = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Scene scene;
    scene.ambient = rng.uniform(0.1, 0.5);
    const int n_lights = static_cast<int>(rng.below(12));  // odd and even counts, and none
    for (int k = 0; k < n_lights; ++k)
      scene.lights.push_back({Vector3d(rng.uniform(-8, 8), rng.uniform(-8, 8), rng.uniform(0, 3)),
                              rng.uniform(0.2, 1.0), rng.uniform(1.0, 12.0)});
    const LambertLights lights(scene);
    for (int k = 0; k < 20; ++k) {
      Vector3d p(rng.uniform(-8, 8), rng.uniform(-8, 8), rng.uniform(0, 3));
      if (n_lights > 0 && k == 0) p = scene.lights[0].position;  // a light at the point (distance 0)
      Vector3d n(rng.normal(), rng.normal(), rng.normal());
      if (k == 1) n = Vector3d(0, 0, 1);  // axis-aligned faces, as the walls and floors
      n.normalize();
      const double packed = lights.irradiance(p, n), plain = lights.irradiance_reference(p, n);
      INFO("trial " << trial << ", point " << k << ", " << n_lights << " lights");
      REQUIRE(std::memcmp(&packed, &plain, sizeof(double)) == 0);
      for (const PointLight& l : scene.lights) ((l.position - p).dot(n) > 0 ? lit : behind) += 1;
    }
  }
  CHECK(lit > 1000);
  CHECK(behind > 1000);
}
