// JSON conversion of Eigen vectors and quaternions used in bus messages: a Vec3 is
// [x, y, z]; a quaternion is [w, x, y, z].
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

namespace nlohmann {

template <>
struct adl_serializer<Eigen::Vector3d> {
  static void to_json(json& j, const Eigen::Vector3d& v) { j = json::array({v.x(), v.y(), v.z()}); }
  static void from_json(const json& j, Eigen::Vector3d& v) {
    if (!j.is_array() || j.size() != 3) throw json::type_error::create(302, "expected [x, y, z]", &j);
    v = Eigen::Vector3d(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
  }
};

template <>
struct adl_serializer<Eigen::Quaterniond> {
  static void to_json(json& j, const Eigen::Quaterniond& q) {
    j = json::array({q.w(), q.x(), q.y(), q.z()});
  }
  static void from_json(const json& j, Eigen::Quaterniond& q) {
    if (!j.is_array() || j.size() != 4) throw json::type_error::create(302, "expected [w, x, y, z]", &j);
    q = Eigen::Quaterniond(j[0].get<double>(), j[1].get<double>(), j[2].get<double>(),
                           j[3].get<double>());
  }
};

}  // namespace nlohmann
