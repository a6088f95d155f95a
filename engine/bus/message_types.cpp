#include "engine/bus/message_types.h"

#include "engine/bus/msgs/body_states.h"
#include "engine/bus/msgs/contacts.h"
#include "engine/bus/msgs/joint_states.h"
#include "engine/bus/msgs/object_event.h"
#include "engine/bus/msgs/taxel_activations.h"

namespace periskin::bus {

std::map<std::string, TopicFactory>& message_types() {
  static std::map<std::string, TopicFactory> types;
  return types;
}

// Built-in message types.
PERISKIN_BUS_MESSAGE(msgs::BodyStates);
PERISKIN_BUS_MESSAGE(msgs::Contacts);
PERISKIN_BUS_MESSAGE(msgs::JointStates);
PERISKIN_BUS_MESSAGE(msgs::ObjectEvent);
PERISKIN_BUS_MESSAGE(msgs::TaxelActivations);

}  // namespace periskin::bus
