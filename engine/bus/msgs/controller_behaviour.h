// Topic controller/<instance>/behaviour (publishers: anyone — a scenario script, the YARP
// adapter, a test): switches an avoidance/reaching controller at run time.
// behaviour: "avoid" (move the activated point along -N), "reach" (along +N) or "off".
#pragma once

#include <string>

#include "engine/bus/msgs/json_eigen.h"

namespace periskin::msgs {

struct ControllerBehaviour {
  static constexpr const char* kType = "periskin.msgs.ControllerBehaviour";
  std::string behaviour;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(ControllerBehaviour, behaviour)

}  // namespace periskin::msgs
