// augplan — the one place where numbers from outside the program are checked.
//
// Every reader (datasets, meshes, layouts, maps, model cards, recordings) and every stage input
// that takes values the user or a file supplied checks them here before they reach geometry code
// (Embree, the TSDF, the planners): finite, within a documented range, counts bounded before
// anything is allocated. A failed check throws InputError whose message names the source
// ("file:line: field: what was expected, got what") so that the user can fix the input.
//
// The documented ranges (docs/robustness.md, "Limits on inputs"):
//   positions, translations   |x| <= kMaxCoordinate (100 km) on every axis
//   rotations                 orthonormal to 1e-3 (columns unit length, det +1)
//   quaternions               finite, norm in [0.5, 2] before normalisation (0 is no rotation)
//   intrinsics                fx, fy in (0, 1e6] px; cx, cy finite, within [-w, 2w] x [-h, 2h];
//                             width, height in [1, kMaxImageSide]
//   counts read from files    bounded by the caller's limit *and* the bytes the file has left
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <stdexcept>
#include <string>

namespace augplan {

constexpr double kMaxCoordinate = 1e5;  // m; a world, a map or a trajectory farther out is a bug
constexpr int kMaxImageSide = 16384;    // px
constexpr double kMaxFocalLength = 1e6; // px

/// Where a value came from: a file (with a 1-based line when the format has lines, 0 = none)
/// and the field within it ("pose row 2", "vertex 17", "input.width"). Cheap to build.
struct InputSource {
  std::string file;
  int line = 0;
  std::string field;

  /// "file:line: field" (parts that are empty are left out).
  std::string describe() const;
  InputSource with_field(std::string f) const { return {file, line, std::move(f)}; }
  InputSource at_line(int l) const { return {file, l, field}; }
};

/// A value from outside that is not acceptable. what() = "<source>: <message>".
class InputError : public std::runtime_error {
 public:
  InputError(const InputSource& source, const std::string& message);
};

/// Throws InputError(source, message).
[[noreturn]] void input_error(const InputSource& source, const std::string& message);

/// `v` when finite, else InputError ("expected a finite number, got nan").
double check_finite(double v, const InputSource& source);

/// `v` when finite and lo <= v <= hi, else InputError naming the range and the unit.
double check_in_range(double v, double lo, double hi, const InputSource& source,
                      const std::string& unit = "");

/// A position or translation: finite and within kMaxCoordinate on every axis (metres).
const Eigen::Vector3d& check_position(const Eigen::Vector3d& p, const InputSource& source);

/// A rigid transform from a file: finite, translation within kMaxCoordinate, rotation
/// orthonormal (tolerance 1e-3) with determinant +1; the bottom row of a 4x4 is 0 0 0 1.
void check_rigid(const Eigen::Matrix4d& T, const InputSource& source);

/// A unit quaternion from a file (x, y, z, w): finite and of norm in [0.5, 2]; returns it
/// normalised. A zero or wildly scaled quaternion is a corrupt record, not a rotation.
Eigen::Quaterniond check_quaternion(double x, double y, double z, double w, const InputSource& source);

/// Pinhole intrinsics of a width x height image (see the ranges above).
void check_intrinsics(double fx, double fy, double cx, double cy, long long width, long long height,
                      const InputSource& source);

/// An element count read from a file: 0 <= n <= limit, and n * bytes_each <= bytes_left when
/// bytes_each > 0 (a count the rest of the file cannot hold is refused before allocating).
std::uint64_t check_count(long double n, std::uint64_t limit, const InputSource& source,
                          std::uint64_t bytes_each = 0, std::uint64_t bytes_left = 0);

}  // namespace augplan
