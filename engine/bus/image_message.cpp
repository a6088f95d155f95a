// msgs::Image: JSON conversion (image data as base64) and registration by type name.
#include <cstring>

#include "engine/bus/message_types.h"
#include "engine/bus/msgs/image.h"
#include "engine/core/base64.h"

namespace periskin::msgs {

float Image::depth_at(int i, int j) const {
  float z = 0;
  std::memcpy(&z, &data[static_cast<std::size_t>(j) * step + static_cast<std::size_t>(i) * 4],
              sizeof z);
  return z;
}

void to_json(nlohmann::json& j, const Image& m) {
  j = nlohmann::json{{"camera", m.camera},         {"robot", m.robot},
                     {"frame", m.frame},           {"frame_index", m.frame_index},
                     {"width", m.width},           {"height", m.height},
                     {"encoding", m.encoding},     {"step", m.step},
                     {"intrinsics", m.intrinsics}, {"p_WC", m.p_WC},
                     {"q_WC", m.q_WC},             {"p_RC", m.p_RC},
                     {"q_RC", m.q_RC},             {"data_base64", core::base64_encode(m.data)}};
}

void from_json(const nlohmann::json& j, Image& m) {
  j.at("camera").get_to(m.camera);
  j.at("robot").get_to(m.robot);
  j.at("frame").get_to(m.frame);
  j.at("frame_index").get_to(m.frame_index);
  j.at("width").get_to(m.width);
  j.at("height").get_to(m.height);
  j.at("encoding").get_to(m.encoding);
  j.at("step").get_to(m.step);
  j.at("intrinsics").get_to(m.intrinsics);
  j.at("p_WC").get_to(m.p_WC);
  j.at("q_WC").get_to(m.q_WC);
  j.at("p_RC").get_to(m.p_RC);
  j.at("q_RC").get_to(m.q_RC);
  m.data = core::base64_decode(j.at("data_base64").get<std::string>());
  if (m.width < 0 || m.height < 0 || m.step < 0 ||
      m.data.size() != static_cast<std::size_t>(m.step) * static_cast<std::size_t>(m.height)) {
    throw nlohmann::json::other_error::create(501, "Image: data size is not step * height", &j);
  }
}

}  // namespace periskin::msgs

namespace periskin::bus {
PERISKIN_BUS_MESSAGE(msgs::Image);
}
