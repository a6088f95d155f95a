// Registers by name the bus message types the YARP adapter publishes (for replay). The
// controller's branch registers the same types; registering twice is harmless.
#include "engine/bus/message_types.h"
#include "engine/bus/msgs/controller_behaviour.h"
#include "engine/bus/msgs/stimulus_sources.h"

namespace periskin::bus {

PERISKIN_BUS_MESSAGE(msgs::ControllerBehaviour);
PERISKIN_BUS_MESSAGE(msgs::StimulusSources);

}  // namespace periskin::bus
