#include "augplan/input_checks.hpp"

#include <cmath>
#include <sstream>

namespace augplan {

namespace {

std::string num(double v) {
  std::ostringstream s;
  s.precision(9);
  s << v;
  return s.str();
}

}  // namespace

std::string InputSource::describe() const {
  std::string s = file;
  if (line > 0) s += ":" + std::to_string(line);
  if (!field.empty()) s += (s.empty() ? "" : ": ") + field;
  return s;
}

InputError::InputError(const InputSource& source, const std::string& message)
    : std::runtime_error(source.describe().empty() ? message : source.describe() + ": " + message) {}

void input_error(const InputSource& source, const std::string& message) {
  throw InputError(source, message);
}

double check_finite(double v, const InputSource& source) {
  if (!std::isfinite(v)) input_error(source, "expected a finite number, got " + num(v));
  return v;
}

double check_in_range(double v, double lo, double hi, const InputSource& source, const std::string& unit) {
  check_finite(v, source);
  if (v < lo || v > hi)
    input_error(source, "expected a value in [" + num(lo) + ", " + num(hi) + "]" +
                            (unit.empty() ? "" : " " + unit) + ", got " + num(v));
  return v;
}

const Eigen::Vector3d& check_position(const Eigen::Vector3d& p, const InputSource& source) {
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(p[i]) || std::abs(p[i]) > kMaxCoordinate)
      input_error(source, "expected a position within " + num(kMaxCoordinate) + " m of the origin with finite "
                          "coordinates, got (" + num(p.x()) + ", " + num(p.y()) + ", " + num(p.z()) + ")");
  }
  return p;
}

void check_rigid(const Eigen::Matrix4d& T, const InputSource& source) {
  if (!T.allFinite()) input_error(source, "expected a transform of finite numbers (found nan or inf)");
  if ((T.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-6)
    input_error(source, "expected the last row of a rigid transform to be 0 0 0 1");
  check_position(T.block<3, 1>(0, 3), source);
  const Eigen::Matrix3d R = T.block<3, 3>(0, 0);
  const double orth = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orth > 1e-3 || R.determinant() < 0)
    input_error(source, "expected a rotation (orthonormal, determinant +1) in the transform, got R^T R - I off by " +
                            num(orth) + " and determinant " + num(R.determinant()));
}

Eigen::Quaterniond check_quaternion(double x, double y, double z, double w, const InputSource& source) {
  const Eigen::Quaterniond q(w, x, y, z);
  const double n = q.norm();
  if (!std::isfinite(n) || n < 0.5 || n > 2.0)
    input_error(source, "expected a unit quaternion (norm in [0.5, 2]), got norm " + num(n));
  return q.normalized();
}

void check_intrinsics(double fx, double fy, double cx, double cy, long long width, long long height,
                      const InputSource& source) {
  if (width < 1 || width > kMaxImageSide || height < 1 || height > kMaxImageSide)
    input_error(source, "expected an image size in [1, " + std::to_string(kMaxImageSide) + "] px, got " +
                            std::to_string(width) + " x " + std::to_string(height));
  check_in_range(fx, 1e-6, kMaxFocalLength, source.with_field(source.field.empty() ? "fx" : source.field + " fx"), "px");
  check_in_range(fy, 1e-6, kMaxFocalLength, source.with_field(source.field.empty() ? "fy" : source.field + " fy"), "px");
  const double w = static_cast<double>(width), h = static_cast<double>(height);
  check_in_range(cx, -w, 2 * w, source.with_field(source.field.empty() ? "cx" : source.field + " cx"), "px");
  check_in_range(cy, -h, 2 * h, source.with_field(source.field.empty() ? "cy" : source.field + " cy"), "px");
}

std::uint64_t check_count(long double n, std::uint64_t limit, const InputSource& source,
                          std::uint64_t bytes_each, std::uint64_t bytes_left) {
  if (!(n >= 0) || n > static_cast<long double>(limit) || n != std::floor(n))
    input_error(source, "expected a count in [0, " + std::to_string(limit) + "], got " + num(static_cast<double>(n)));
  const auto count = static_cast<std::uint64_t>(n);
  if (bytes_each > 0 && count > bytes_left / bytes_each)
    input_error(source, (bytes_each == 1 ? std::to_string(count) + " bytes"
                                          : "a count of " + std::to_string(count) + " needs " +
                                                std::to_string(count * bytes_each) + " bytes (" +
                                                std::to_string(bytes_each) + " each)") +
                            ", but only " + std::to_string(bytes_left) + " bytes are left in the file");
  return count;
}

}  // namespace augplan
