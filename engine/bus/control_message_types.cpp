// Registers the controller's and the stimulus plugins' message types by name (replay).
#include "engine/bus/message_types.h"
#include "engine/bus/msgs/controller_behaviour.h"
#include "engine/bus/msgs/controller_state.h"
#include "engine/bus/msgs/stimulus_sources.h"

namespace periskin::bus {

PERISKIN_BUS_MESSAGE(msgs::ControllerBehaviour);
PERISKIN_BUS_MESSAGE(msgs::ControllerState);
PERISKIN_BUS_MESSAGE(msgs::StimulusSources);

}  // namespace periskin::bus
