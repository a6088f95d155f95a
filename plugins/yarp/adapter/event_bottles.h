// The Bottle layouts of the original iCub PPS software (see plugins/yarp/README.md):
//
//  skin_events (iCub::skinDynLib::skinContactList, /skinManager/skin_events:o): a Bottle of
//    contacts, each a list of 8:
//      ((contactId bodyPart linkNumber skinPart) (CoP x y z) (F x y z) (Mu x y z)
//       (geoCenter x y z) (normalDir x y z) (taxelId ...) pressure)
//    positions in the link frame (m), force in N, pressure 0..255.
//  stimulus events (/visuoTactileRF/events:i): a Bottle of stimuli, each
//      (x y z vx vy vz radius "src" [threat])   root frame, m and m/s, radius -1 = a point
//  PPS aggregated events (/visuoTactileRF/pps_events_aggreg:o): a Bottle with one list per
//    skin part with an event:
//      (skinPartEnum x y z nx ny nz X Y Z NX NY NZ maxActivation "skinPartName")
//    the first six in the link frame, the second six in the root frame, activation 0..1.
//
// Decoders skip (and count) entries that do not have the layout; they never throw.
#pragma once

#include <string>
#include <vector>

#include "engine/bus/msgs/skin_contacts.h"
#include "engine/bus/msgs/stimulus_sources.h"
#include "engine/core/frames.h"
#include "plugins/yarp/adapter/icub_parts.h"
#include "plugins/yarp/wire/bottle.h"

namespace periskin::yarp {

/// Appends the contacts of one skin part to a skin_events Bottle; contact ids continue from
/// next_id (incremented).
void append_skin_events(Bottle& out, const IcubSkinPart& part, const msgs::SkinContacts& contacts,
                        int& next_id);

/// A decoded skin_events Bottle, grouped by skin part (bus part name = the iCub port name,
/// e.g. left_forearm). Only the *_P fields are set.
struct DecodedSkinEvents {
  std::vector<msgs::SkinContacts> parts;
  int skipped = 0;  ///< entries without the layout or with an unknown skin part
};
DecodedSkinEvents decode_skin_events(const Bottle& b);

/// A stimulus of the original events:i layout.
struct StimulusEvent {
  Vec3 p_R = Vec3::Zero();  ///< m, root frame
  Vec3 v_R = Vec3::Zero();  ///< m/s, root frame
  double radius = -1.0;     ///< m; -1: a point
  std::string source;
  double threat = 0.0;
};
struct DecodedStimuli {
  std::vector<StimulusEvent> events;
  int skipped = 0;
};
DecodedStimuli decode_stimuli(const Bottle& b);
Bottle encode_stimuli(const std::vector<StimulusEvent>& events);

/// One entry of pps_events_aggreg.
struct AggregEvent {
  IcubSkinPart part;
  Vec3 p_F = Vec3::Zero(), n_F = Vec3::UnitZ();  ///< link frame
  Vec3 p_R = Vec3::Zero(), n_R = Vec3::UnitZ();  ///< root frame
  double activation = 0.0;
};
Bottle encode_aggreg(const std::vector<AggregEvent>& events);
struct DecodedAggreg {
  std::vector<AggregEvent> events;
  int skipped = 0;
};
DecodedAggreg decode_aggreg(const Bottle& b);

}  // namespace periskin::yarp
