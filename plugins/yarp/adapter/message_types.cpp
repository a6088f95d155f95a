// Registers by name the bus message types the YARP adapter publishes (for replay). The
// controller and pps plugins register the same types; registering twice is harmless.
#include "engine/bus/message_types.h"
#include "engine/bus/msgs/controller_behaviour.h"
#include "engine/bus/msgs/pps_command.h"
#include "engine/bus/msgs/stimulus_sources.h"

namespace periskin::bus {

PERISKIN_BUS_MESSAGE(msgs::ControllerBehaviour);
PERISKIN_BUS_MESSAGE(msgs::StimulusSources);
PERISKIN_BUS_MESSAGE(msgs::PpsCommand);

}  // namespace periskin::bus
