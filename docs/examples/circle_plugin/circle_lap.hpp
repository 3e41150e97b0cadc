// A custom message shared by two plugins of this example: libaugplan_circle emits it
// (example.lap_counter), libaugplan_lap_report consumes it (example.lap_report).
// Both include this one header, so they agree on the layout. The runtime matches the type by
// its namespaced name "example.CircleLap" (the family of the stages that own it), and refuses
// two loaded libraries that declare that name with different layouts.
#pragma once

#include <augplan/message.hpp>

namespace circle_example {

// [doc:message]
/// One completed lap around the circle's centre (the world origin).
struct CircleLap : augplan::Message {
  AUGPLAN_MESSAGE_NAMED(CircleLap, "example.CircleLap")  // the name ports and `augplan inspect` show
  int lap = 0;            // 1 for the first completed lap
  double duration = 0.0;  // s since the previous lap (or since the first pose)
};
// [doc:end]

}  // namespace circle_example
