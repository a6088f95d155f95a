// Topic <prefix>/command (default pps/command; subscriber: the PPS learner plugin): switches
// learning at run time and resets the learned model. Registered for replay by the pps plugin.
//
//   action  "learning_on"    start learning (exploration): buffer samples, train on contacts
//           "learning_off"   stop learning (exploitation): nothing is buffered or counted
//           "clear_buffers"  drop every buffered sample, keep the counts
//           "reset"          drop every buffered sample and every count (the model forgets)
//           "save"           write the model now to `path` (atomic; the model file format)
//           "load"           replace the model by the file at `path` (ours or the original
//                            .ini); it must hold the learner's parts with the same
//                            representatives, else the command is refused with a warning
//   part    "" = every part of the learner, else one skin part name (ignored by save/load)
//   path    save/load: a model file; relative paths are in the run's output folder
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace periskin::msgs {

struct PpsCommand {
  static constexpr const char* kType = "periskin.msgs.PpsCommand";
  std::string action;
  std::string part;
  std::string path;
};
// Recordings made before `path` existed still load (missing fields take their defaults).
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(PpsCommand, action, part, path)

}  // namespace periskin::msgs
