// YARP Bottles as JSON (yarp_bottle_json.h).
#include "tools/periskin/yarp_bottle_json.h"

#include "engine/core/base64.h"

namespace periskin::cli {

nlohmann::json value_json(const yarp::Value& v) {
  if (v.is_list()) return bottle_json(v.as_list());
  if (v.is_vocab()) return {{"vocab", v.as_vocab()}};
  if (v.is_int()) return v.as_int();
  if (v.is_float()) return v.as_double();
  if (v.is_string()) return v.as_string();
  const std::string& b = v.as_string();
  return {{"blob", core::base64_encode(reinterpret_cast<const std::uint8_t*>(b.data()), b.size())}};
}

nlohmann::json bottle_json(const yarp::Bottle& b) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& v : b) a.push_back(value_json(v));
  return a;
}

}  // namespace periskin::cli
