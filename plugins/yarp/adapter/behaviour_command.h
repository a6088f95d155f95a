// The RPC commands of the adapter's port /<prefix>/rpc:i (what `yarp rpc` users type):
//
//   set behaviour avoid|reach|off   (also "behavior"; avoidance, reaching, catching, stop
//                                    are accepted as in the original /avoidance/rpc:i)
//   get behaviour                   -> [ok] "<behaviour>"
//   learning on|off                 the PPS learner (pps/command: learning_on/off)
//   reset [part]                    the learner forgets (reset), as /visuoTactileRF/rpc:i
//   clear [part]                    the learner drops its buffers (clear_buffers)
//   help                            -> [ok] "<the commands>"
//
// Replies are [ok] "<behaviour>" or [fail] "<reason>". Words may be strings or vocabs.
#pragma once

#include <optional>
#include <string>

#include "plugins/yarp/wire/bottle.h"

namespace periskin::yarp {

struct BehaviourRequest {
  Bottle reply;
  std::optional<std::string> set;  ///< the behaviour to switch to, for "set"
  /// A learner command (msgs::PpsCommand action, and part: "" = every part).
  std::optional<std::string> learner_action;
  std::string learner_part;
};

/// current: the behaviour the controller has now (for "get" and replies).
BehaviourRequest handle_behaviour_command(const Bottle& request, const std::string& current);

/// "avoid", "reach" or "off" for any accepted spelling; nullopt otherwise.
std::optional<std::string> normalize_behaviour(const std::string& word);

}  // namespace periskin::yarp
