// Vehicle states and explorer options shared by the re-planning loop's tests.
#pragma once

#include <Eigen/Core>

#include "augplan/explore/local_explorer.hpp"
#include "augplan/messages.hpp"

namespace explore_test {

inline augplan::VehicleState at_rest(const Eigen::Vector3d& p) {
  augplan::VehicleState s;
  s.position = p;
  return s;
}

/// The state on `t` at `tau` seconds after its start.
inline augplan::VehicleState on(const augplan::Trajectory& t, double tau) {
  augplan::VehicleState s;
  s.position = t.evaluate(tau, 0);
  s.velocity = t.evaluate(tau, 1);
  s.acceleration = t.evaluate(tau, 2);
  return s;
}

/// Straight-line progress only (no gain, no cost-to-go guidance): for cases that test the
/// re-planning loop's mechanics; the guide has its own tests (test_escape.cpp).
inline augplan::explore::ExplorerOptions greedy() {
  augplan::explore::ExplorerOptions o;
  o.selection.w_gain = 0.0;
  o.use_guidance = false;
  return o;
}

}  // namespace explore_test
