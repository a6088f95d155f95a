#include "plugins/yarp/adapter/joint_command.h"

#include <cmath>

namespace periskin::yarp {

std::optional<JointCommand> parse_joint_command(const Bottle& b, std::size_t max_values,
                                                std::string* why) {
  auto fail = [&](const std::string& r) -> std::optional<JointCommand> {
    if (why) *why = r;
    return std::nullopt;
  };
  if (b.empty()) return fail("empty command");
  std::string word;
  if (b[0].is_vocab()) word = b[0].as_vocab();
  else if (b[0].is_string()) word = b[0].as_string();
  else return fail("expected [vel] or [pos] first");
  JointCommand c;
  if (word == "vel") c.mode = JointCommand::Mode::kVelocity;
  else if (word == "pos") c.mode = JointCommand::Mode::kPosition;
  else return fail("unknown command '" + word.substr(0, 32) + "' (expected vel or pos)");
  if (b.size() < 2) return fail("no joint values");
  if (b.size() - 1 > max_values) {
    return fail(std::to_string(b.size() - 1) + " values for a part of " + std::to_string(max_values) + " joints");
  }
  for (std::size_t i = 1; i < b.size(); ++i) {
    if (!b[i].is_int() && !b[i].is_float()) return fail("value " + std::to_string(i) + " is not a number");
    const double v = b[i].as_double();
    if (!std::isfinite(v)) return fail("value " + std::to_string(i) + " is not finite");
    c.values.push_back(v);
  }
  return c;
}

Bottle encode_joint_command(const JointCommand& c) {
  Bottle b;
  b.add_vocab32(c.mode == JointCommand::Mode::kVelocity ? "vel" : "pos");
  for (double v : c.values) b.add_float64(v);
  return b;
}

}  // namespace periskin::yarp
