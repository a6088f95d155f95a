// Topic world/contacts (publisher: plugin ground_truth): contact points after a step.
//
// For each touching pair (a, b): p_W the contact point (on b) in world coordinates, n_W the
// contact normal pointing from b towards a, depth the penetration (m, >= 0), impulse the
// normal impulse applied in the step (N s).
#pragma once

#include <string>
#include <vector>

#include "engine/bus/msgs/json_eigen.h"

namespace periskin::msgs {

struct Contact {
  std::string body_a;
  std::string body_b;
  int id_a = -1;
  int id_b = -1;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d n_W = Eigen::Vector3d::UnitZ();
  double depth = 0.0;
  double impulse = 0.0;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Contact, body_a, body_b, id_a, id_b, p_W, n_W, depth, impulse)

struct Contacts {
  static constexpr const char* kType = "periskin.msgs.Contacts";
  std::vector<Contact> contacts;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Contacts, contacts)

}  // namespace periskin::msgs
