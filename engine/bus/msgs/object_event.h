// Topic stimulus/events (publishers: stimulus plugins): something happened to an object
// that a stimulus plugin manages, e.g. "spawned", "released", "landed", "removed".
// p_W is the object's position in the world frame at the event (m).
#pragma once

#include <string>

#include "engine/bus/msgs/json_eigen.h"

namespace periskin::msgs {

struct ObjectEvent {
  static constexpr const char* kType = "periskin.msgs.ObjectEvent";
  std::string object;
  std::string event;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(ObjectEvent, object, event, p_W)

}  // namespace periskin::msgs
