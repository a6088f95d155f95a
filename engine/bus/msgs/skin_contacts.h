// Topic skin/<part>/contacts (publisher: plugin skin): contact events of one skin part, the
// information of iCub's skinContactList (one entry per group of neighbouring active
// taxels; published every skin update, empty when nothing touches).
//
// frame: the part frame P the *_P fields are in (the position file's frame; iCub reports
//   skin contacts in the link frame). Per contact:
//   taxels          ascending taxel ids above the activation threshold
//   cop_P, cop_W    centre of pressure (pressure-weighted taxel positions), m
//   geo_center_P/W  mean taxel position, m
//   normal_P/W      pressure-weighted mean taxel normal (unit)
//   pressure        mean taxel value, 0..255;  force  total normal contact force, N
//   objects         names of the bodies touching it
#pragma once

#include <string>
#include <vector>

#include "engine/bus/msgs/json_eigen.h"

namespace periskin::msgs {

struct SkinContact {
  std::vector<int> taxels;
  Eigen::Vector3d cop_P = Eigen::Vector3d::Zero();
  Eigen::Vector3d cop_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d geo_center_P = Eigen::Vector3d::Zero();
  Eigen::Vector3d geo_center_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal_P = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d normal_W = Eigen::Vector3d::UnitZ();
  double pressure = 0.0;
  double force = 0.0;
  std::vector<std::string> objects;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(SkinContact, taxels, cop_P, cop_W, geo_center_P, geo_center_W,
                                   normal_P, normal_W, pressure, force, objects)

struct SkinContacts {
  static constexpr const char* kType = "periskin.msgs.SkinContacts";
  std::string part;
  std::string frame;
  std::vector<SkinContact> contacts;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(SkinContacts, part, frame, contacts)

}  // namespace periskin::msgs
