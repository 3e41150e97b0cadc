// A message type defined by a plugin (not the SDK): proves that plugin-defined types work.
#pragma once

#include "augplan/message.hpp"

namespace augplan::testkit {

struct TestNumber : Message {
  AUGPLAN_MESSAGE_NAMED(TestNumber, "test.TestNumber")
  double value = 0.0;
};

}  // namespace augplan::testkit
