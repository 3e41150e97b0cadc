// Perfect-tracking MAV; see mav_model.hpp.
#include "mav_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace augplan::motion {
namespace {
constexpr double kPi = 3.14159265358979323846;
double wrap(double a) {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a <= 0) a += 2.0 * kPi;
  return a - kPi;
}
}  // namespace

MavSimulator::MavSimulator(MavParams params)
    : params_(std::move(params)), hold_(params_.start_position), yaw_(wrap(params_.start_yaw)),
      last_position_(params_.start_position) {
  if (!(params_.max_yaw_rate > 0)) throw std::invalid_argument("max_yaw_rate must be > 0");
  if (params_.yaw_time_constant < 0) throw std::invalid_argument("yaw_time_constant must be >= 0");
}

void MavSimulator::reset(const Eigen::Vector3d& position, double yaw) {
  active_.reset();
  pending_.reset();
  hold_ = position;
  last_position_ = position;
  yaw_ = wrap(yaw);
}

void MavSimulator::set_trajectory(std::shared_ptr<const Trajectory> trajectory) {
  if (trajectory) pending_ = std::move(trajectory);
}

VehicleState MavSimulator::step(double t) {
  const double dt = last_t_ ? std::max(0.0, t - *last_t_) : 0.0;
  last_t_ = t;
  if (pending_ && t >= pending_->t_start - 1e-9) {
    if (pending_->empty()) {
      hold_ = last_position_;
      active_.reset();
    } else {
      active_ = std::move(pending_);
    }
    pending_.reset();
  }

  VehicleState s;
  s.stamp = t;
  if (active_) {
    const double tau = t - active_->t_start;
    const double T = active_->duration();
    s.position = active_->evaluate(tau, 0);
    if (tau < T) {
      s.velocity = active_->evaluate(tau, 1);
      s.acceleration = active_->evaluate(tau, 2);
    } else {
      // Finished: hold the end point; stop tracking so a later hover keeps this position.
      hold_ = s.position;
      active_.reset();
    }
  } else {
    s.position = hold_;
  }
  last_position_ = s.position;

  std::optional<double> target;
  if (params_.yaw_commanded && heading_) target = *heading_;
  else if (params_.yaw_follows_velocity && s.velocity.head<2>().norm() >= params_.min_speed_for_yaw)
    target = std::atan2(s.velocity.y(), s.velocity.x());
  if (target) {
    double change = wrap(*target - yaw_);
    if (params_.yaw_time_constant > 0) change *= 1.0 - std::exp(-dt / params_.yaw_time_constant);
    const double limit = params_.max_yaw_rate * dt;
    yaw_ = wrap(yaw_ + std::clamp(change, -limit, limit));
  }
  s.yaw = yaw_;
  return s;
}

}  // namespace augplan::motion
