// Topic <prefix>/command (default pps/command; subscriber: the PPS learner plugin): switches
// learning at run time and resets the learned model. Registered for replay by the pps plugin.
//
//   action  "learning_on"    start learning (exploration): buffer samples, train on contacts
//           "learning_off"   stop learning (exploitation): nothing is buffered or counted
//           "clear_buffers"  drop every buffered sample, keep the counts
//           "reset"          drop every buffered sample and every count (the model forgets)
//   part    "" = every part of the learner, else one skin part name
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace periskin::msgs {

struct PpsCommand {
  static constexpr const char* kType = "periskin.msgs.PpsCommand";
  std::string action;
  std::string part;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(PpsCommand, action, part)

}  // namespace periskin::msgs
