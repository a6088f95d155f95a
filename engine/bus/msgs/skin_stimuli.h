// Topic skin/<part>/stimuli (publisher: plugin skin): every stimulus inside the receptive
// field of a taxel of one skin part, in that taxel's frame T — the PPS learner's input.
//
// Taxel frame T: origin at the taxel, +z the outward normal, x/y as iCub's skinDynLib
//   (engine/skin/taxel_frame.h). Per (taxel, stimulus), ascending taxel id:
//   p_TS     m    the stimulus point in T ("point" says which: "center" = geometric centre
//                 of the object, paper eq. 1; "nearest" = its surface point nearest the taxel)
//   v_TS_T   m/s  velocity of that point relative to the taxel, rotated into T (not
//                 translated); "velocity" = "relative" or "world" (the stimulus's own)
//   D        m    sgn(p·z)|p| (eq. 1);   TTC  s  -|p|^2/(p·v) (eq. 2), null = +inf
//   ray_distance  m  nearest ray hit of this taxel on this stimulus, null = none
//   representative   the taxel's taxel2Repr entry (-1 none)
#pragma once

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "engine/bus/msgs/json_eigen.h"

namespace periskin::msgs {

struct TaxelStimulus {
  int taxel = -1;
  int representative = -1;
  std::string object;
  int body = -1;
  Eigen::Vector3d p_TS = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_TS_T = Eigen::Vector3d::Zero();
  double D = 0.0;
  double TTC = std::numeric_limits<double>::infinity();
  double ray_distance = std::numeric_limits<double>::infinity();
};

namespace detail {
inline nlohmann::json finite_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); }
inline double null_is_inf(const nlohmann::json& j) {
  return j.is_null() ? std::numeric_limits<double>::infinity() : j.get<double>();
}
}  // namespace detail

inline void to_json(nlohmann::json& j, const TaxelStimulus& s) {
  j = nlohmann::json{{"taxel", s.taxel}, {"representative", s.representative}, {"object", s.object},
                     {"body", s.body}, {"p_TS", s.p_TS}, {"v_TS_T", s.v_TS_T}, {"D", s.D},
                     {"TTC", detail::finite_or_null(s.TTC)},
                     {"ray_distance", detail::finite_or_null(s.ray_distance)}};
}
inline void from_json(const nlohmann::json& j, TaxelStimulus& s) {
  j.at("taxel").get_to(s.taxel);
  j.at("representative").get_to(s.representative);
  j.at("object").get_to(s.object);
  j.at("body").get_to(s.body);
  j.at("p_TS").get_to(s.p_TS);
  j.at("v_TS_T").get_to(s.v_TS_T);
  j.at("D").get_to(s.D);
  s.TTC = detail::null_is_inf(j.at("TTC"));
  s.ray_distance = detail::null_is_inf(j.at("ray_distance"));
}

struct SkinStimuli {
  static constexpr const char* kType = "periskin.msgs.SkinStimuli";
  std::string part;
  std::string point = "center";
  std::string velocity = "relative";
  std::vector<TaxelStimulus> stimuli;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(SkinStimuli, part, point, velocity, stimuli)

}  // namespace periskin::msgs
