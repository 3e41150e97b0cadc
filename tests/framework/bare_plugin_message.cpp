// Must NOT compile (ctest framework_bare_plugin_message_does_not_compile): a plugin's message
// declared with the core macro gets a bare name; AUGPLAN_MESSAGE_NAMED is the plugin's macro.
#include <augplan/message.hpp>

struct CircleLap : augplan::Message {
  AUGPLAN_MESSAGE(CircleLap)
  int lap = 0;
};
