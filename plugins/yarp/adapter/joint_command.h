// The joint command Bottle of the adapter's streaming command ports
// (/<prefix>/<part>/command:i in simulator-as-robot mode, /<local>/<part>/command:o in
// real-robot mode):
//
//   [vel] v0 v1 ... vn     joint velocities, deg/s, iCub motor order of the part
//   [pos] q0 q1 ... qn     joint positions, deg
//
// The mode word is a vocab or a string ("vel"/"pos"); values are ints or floats, at most the
// part's joint count (a shorter list commands the first joints only).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "plugins/yarp/wire/bottle.h"

namespace periskin::yarp {

struct JointCommand {
  enum class Mode { kVelocity, kPosition };
  Mode mode = Mode::kVelocity;
  std::vector<double> values;  ///< deg/s or deg
};

/// nullopt (and a reason in *why) when b is not a command of that layout or holds more than
/// max_values values, or a value that is not finite.
std::optional<JointCommand> parse_joint_command(const Bottle& b, std::size_t max_values,
                                                std::string* why = nullptr);
Bottle encode_joint_command(const JointCommand& c);

}  // namespace periskin::yarp
