// The SDK's checks on numbers from outside (augplan/input_checks.hpp).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "augplan/input_checks.hpp"

using namespace augplan;

namespace {
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}
const InputSource kSrc{"seq/frame-000001.pose.txt", 3, "pose"};
}  // namespace

TEST_CASE("input checks: finite numbers and ranges name their source", "[input_checks]") {
  CHECK(check_finite(1.5, kSrc) == 1.5);
  CHECK(error_of([] { check_finite(std::nan(""), kSrc); }) ==
        "seq/frame-000001.pose.txt:3: pose: expected a finite number, got nan");
  CHECK(error_of([] { check_in_range(7, 0, 5, {"card.yaml", 0, "input.std"}, "m"); }) ==
        "card.yaml: input.std: expected a value in [0, 5] m, got 7");
  CHECK(error_of([] { check_in_range(INFINITY, 0, INFINITY, kSrc); }) != "accepted");
  CHECK(InputSource{"", 0, "z_max"}.describe() == "z_max");
}

TEST_CASE("input checks: positions, rigid transforms and quaternions", "[input_checks]") {
  CHECK(error_of([] { check_position({1, 2, 3}, kSrc); }) == "accepted");
  CHECK_THAT(error_of([] { check_position({1e12, 0, 0}, kSrc); }), Catch::Contains("within 100000 m"));
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.block<3, 3>(0, 0) = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T(0, 3) = 4;
  CHECK(error_of([&] { check_rigid(T, kSrc); }) == "accepted");
  Eigen::Matrix4d scaled = T;
  scaled.block<3, 3>(0, 0) *= 2.0;
  CHECK_THAT(error_of([&] { check_rigid(scaled, kSrc); }), Catch::Contains("orthonormal"));
  Eigen::Matrix4d mirrored = Eigen::Matrix4d::Identity();
  mirrored(2, 2) = -1;
  CHECK_THAT(error_of([&] { check_rigid(mirrored, kSrc); }), Catch::Contains("determinant -1"));
  Eigen::Matrix4d far = T;
  far(1, 3) = 1e12;
  CHECK_THAT(error_of([&] { check_rigid(far, kSrc); }), Catch::Contains("within 100000 m"));
  Eigen::Matrix4d bottom = T;
  bottom(3, 0) = 1;
  CHECK_THAT(error_of([&] { check_rigid(bottom, kSrc); }), Catch::Contains("0 0 0 1"));
  CHECK(check_quaternion(0, 0, 0, 2, kSrc).w() == Approx(1.0));
  CHECK_THAT(error_of([] { check_quaternion(0, 0, 0, 0, kSrc); }), Catch::Contains("norm 0"));
}

TEST_CASE("input checks: intrinsics and counts", "[input_checks]") {
  CHECK(error_of([] { check_intrinsics(525, 525, 319.5, 239.5, 640, 480, kSrc); }) == "accepted");
  CHECK_THAT(error_of([] { check_intrinsics(525, 525, std::nan(""), 239.5, 640, 480, {"camera.yaml", 0, ""}); }),
             Catch::Contains("camera.yaml: cx: expected a finite number"));
  CHECK_THAT(error_of([] { check_intrinsics(525, 525, 1e308, 239.5, 640, 480, kSrc); }), Catch::Contains("[-640, 1280]"));
  CHECK_THAT(error_of([] { check_intrinsics(525, 525, 319.5, 239.5, 0, 480, kSrc); }), Catch::Contains("0 x 480"));
  CHECK_THAT(error_of([] { check_intrinsics(-1, 525, 319.5, 239.5, 640, 480, kSrc); }), Catch::Contains("fx"));
  CHECK(check_count(12, 100, kSrc) == 12);
  CHECK_THAT(error_of([] { check_count(1e18, 1u << 30, kSrc); }), Catch::Contains("count in [0, 1073741824]"));
  CHECK_THAT(error_of([] { check_count(-1, 10, kSrc); }), Catch::Contains("got -1"));
  CHECK_THAT(error_of([] { check_count(1000, 1u << 30, kSrc, 12, 1200); }), Catch::Contains("only 1200 bytes are left"));
  CHECK(check_count(100, 1u << 30, kSrc, 12, 1200) == 100);
}
