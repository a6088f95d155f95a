// Topic skin/<part>/proximity (publisher: plugin skin): what the receptive-field rays of one
// skin part see, at the skin rate.
//
// hits: one entry per taxel whose rays hit a stimulus, ascending taxel id (the channel id
//   of the part's position file): distance (m) along the ray from the taxel to the nearest
//   stimulus surface, in [0, range]; object/body: that stimulus. Taxels seeing nothing are
//   absent. range (m) and rays (per taxel) describe the field.
#pragma once

#include <string>
#include <vector>

#include "engine/bus/msgs/json_eigen.h"

namespace periskin::msgs {

struct ProximityHit {
  int taxel = -1;
  double distance = 0.0;
  std::string object;
  int body = -1;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(ProximityHit, taxel, distance, object, body)

struct SkinProximity {
  static constexpr const char* kType = "periskin.msgs.SkinProximity";
  std::string part;
  double range = 0.2;
  int rays = 1;
  std::vector<ProximityHit> hits;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(SkinProximity, part, range, rays, hits)

}  // namespace periskin::msgs
