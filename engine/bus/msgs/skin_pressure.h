// Topic skin/<part>/pressure (publisher: plugin skin): the part's compensated tactile
// values, like iCub's /icub/skin/<part>_comp.
//
// values: one per channel of the part's position file (values[id] = taxel id), 0..255
//   (0 = untouched; channels without a sensing taxel, thermal pads and dead taxels read 0).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace periskin::msgs {

struct SkinPressure {
  static constexpr const char* kType = "periskin.msgs.SkinPressure";
  std::string part;
  std::vector<double> values;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(SkinPressure, part, values)

}  // namespace periskin::msgs
