// Registration of the PPS learner's message types (engine/bus/msgs/pps_*.h) for replay.
#include "engine/bus/message_types.h"
#include "engine/bus/msgs/pps_aggregate.h"
#include "engine/bus/msgs/pps_command.h"
#include "engine/bus/msgs/pps_learning_event.h"

namespace periskin::bus {

PERISKIN_BUS_MESSAGE(msgs::PpsCommand);
PERISKIN_BUS_MESSAGE(msgs::PpsLearningEvent);
PERISKIN_BUS_MESSAGE(msgs::PpsAggregate);

}  // namespace periskin::bus
