// Registration of the skin's message types (engine/bus/msgs/skin_*.h) for replay.
#include "engine/bus/message_types.h"
#include "engine/bus/msgs/skin_contacts.h"
#include "engine/bus/msgs/skin_pressure.h"
#include "engine/bus/msgs/skin_proximity.h"
#include "engine/bus/msgs/skin_stimuli.h"

namespace periskin::bus {

PERISKIN_BUS_MESSAGE(msgs::SkinProximity);
PERISKIN_BUS_MESSAGE(msgs::SkinStimuli);
PERISKIN_BUS_MESSAGE(msgs::SkinPressure);
PERISKIN_BUS_MESSAGE(msgs::SkinContacts);

}  // namespace periskin::bus
