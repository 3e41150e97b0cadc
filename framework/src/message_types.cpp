// Out-of-line members of the SDK message types and interfaces.
#include <algorithm>
#include <cmath>

#include "augplan/messages.hpp"
#include "augplan/stage.hpp"

namespace augplan {

Message::~Message() = default;
MapQuery::~MapQuery() = default;
WorldModel::~WorldModel() = default;
Stage::~Stage() = default;
StageContext::~StageContext() = default;
Io::~Io() = default;

void Io::throw_type_mismatch(std::string_view port, std::string_view wanted,
                             std::string_view got) {
  throw std::logic_error("input '" + std::string(port) + "' read as " + std::string(wanted) +
                         " but carries " + std::string(got));
}

const char* to_string(VoxelState s) {
  switch (s) {
    case VoxelState::Unknown: return "unknown";
    case VoxelState::Free: return "free";
    case VoxelState::Occupied: return "occupied";
  }
  return "?";
}

const char* to_string(Material m) {
  switch (m) {
    case Material::None: return "none";
    case Material::Textured: return "textured";
    case Material::Textureless: return "textureless";
    case Material::IrAbsorbing: return "ir_absorbing";
    case Material::Specular: return "specular";
  }
  return "?";
}

std::optional<Eigen::Vector3d> MapQuery::raycast(const Eigen::Vector3d& origin,
                                                 const Eigen::Vector3d& direction,
                                                 double max_range, bool unknown_blocks) const {
  const double n = direction.norm();
  if (n <= 0.0 || max_range <= 0.0) return std::nullopt;
  const Eigen::Vector3d d = direction / n;
  // Half-voxel steps: cannot skip a whole voxel along the ray.
  const double step = 0.5 * resolution();
  for (double t = 0.0; t <= max_range; t += step) {
    const Eigen::Vector3d p = origin + t * d;
    const VoxelState s = state(p);
    if (s == VoxelState::Occupied || (unknown_blocks && s == VoxelState::Unknown)) return p;
  }
  return std::nullopt;
}

VoxelState MapQuery::observed_state(const Eigen::Vector3d& p_world) const { return state(p_world); }

std::optional<double> MapQuery::surface_distance(const Eigen::Vector3d& p_world) const {
  const auto d = distance(p_world);
  if (!d) return std::nullopt;
  return d->distance;
}

std::optional<double> MapQuery::surface_scale(const Eigen::Vector3d&) const { return std::nullopt; }

const char* to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::Success: return "success";
    case PlanStatus::NoPath: return "no_path";
    case PlanStatus::StartInvalid: return "start_invalid";
    case PlanStatus::GoalInvalid: return "goal_invalid";
    case PlanStatus::Timeout: return "timeout";
    case PlanStatus::InCollision: return "in_collision";
    case PlanStatus::Failed: return "failed";
    case PlanStatus::Unknown: return "unknown";
  }
  return "unknown";
}

double Path::length() const {
  double total = 0.0;
  for (std::size_t i = 1; i < waypoints.size(); ++i) total += (waypoints[i] - waypoints[i - 1]).norm();
  return total;
}

double Trajectory::duration() const {
  double total = 0.0;
  for (const auto& s : segments) total += s.duration;
  return total;
}

Eigen::Vector3d Trajectory::evaluate(double t, int order) const {
  if (segments.empty()) return Eigen::Vector3d::Zero();
  t = std::clamp(t, 0.0, duration());
  std::size_t i = 0;
  while (i + 1 < segments.size() && t > segments[i].duration) {
    t -= segments[i].duration;
    ++i;
  }
  const auto& seg = segments[i];
  t = std::min(t, seg.duration);
  Eigen::Vector3d result = Eigen::Vector3d::Zero();
  const int n = static_cast<int>(seg.coefficients.cols());
  for (int k = order; k < n; ++k) {
    double factor = 1.0;  // k! / (k - order)!
    for (int j = 0; j < order; ++j) factor *= static_cast<double>(k - j);
    result += seg.coefficients.col(k) * (factor * std::pow(t, k - order));
  }
  return result;
}

Metrics& Metrics::set(std::string key, double value) {
  for (auto& [k, v] : values) {
    if (k == key) {
      v = value;
      return *this;
    }
  }
  values.emplace_back(std::move(key), value);
  return *this;
}

Metrics& Metrics::label(std::string key, std::string value) {
  for (auto& [k, v] : labels) {
    if (k == key) {
      v = std::move(value);
      return *this;
    }
  }
  labels.emplace_back(std::move(key), std::move(value));
  return *this;
}

std::optional<double> Metrics::value(std::string_view key) const {
  for (const auto& [k, v] : values)
    if (k == key) return v;
  return std::nullopt;
}

}  // namespace augplan
