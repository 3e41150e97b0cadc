// augplan — HeadingCommand, the planner's yaw command to a vehicle.
//
// A message of its own header (not messages.hpp): only the planners and vehicles that exchange it
// include it. Not a core message, so it has a namespaced type name, "motion.HeadingCommand"
// (the motion family's vehicles consume it), like a plugin's message. World frame, z up, radians.
#pragma once

#include "augplan/message.hpp"

namespace augplan {

/// A heading the vehicle should turn to: the planner's yaw command when the camera is not to
/// follow the direction of travel (sim.mav with yaw: command, plan.local_explorer's heading).
struct HeadingCommand : Message {
  AUGPLAN_MESSAGE_NAMED(HeadingCommand, "motion.HeadingCommand")
  double yaw = 0.0;  // rad, about world z
};

}  // namespace augplan
