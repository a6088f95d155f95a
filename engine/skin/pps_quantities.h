// D and TTC of a stimulus seen from a taxel (Roncone et al. 2016, eqs. 1-2).
//
// Inputs in the taxel frame T (+z = outward normal): d = p_TS, the displacement from the
// taxel to the stimulus point (m), and v = v_TS_T, the stimulus velocity relative to the
// taxel, expressed in T (m/s; rotated into T, never translated).
//   D   = sgn(d·z) |d|                       (m; negative behind the skin)
//   TTC = -sgn(d·v) |d| / |v_d|  = -|d|^2 / (d·v)   (s; v_d = projection of v on d)
// d·v = 0 (static or tangential motion) gives TTC = +inf; |d| = 0 (touching) gives 0.
#pragma once

#include <limits>

#include "engine/core/frames.h"

namespace periskin::skin {

inline double pps_distance(const Vec3& p_TS) {
  const double n = p_TS.norm();
  return p_TS.z() < 0.0 ? -n : n;
}

inline double time_to_contact(const Vec3& p_TS, const Vec3& v_TS_T) {
  const double d2 = p_TS.squaredNorm();
  if (d2 == 0.0) return 0.0;
  const double dv = p_TS.dot(v_TS_T);
  if (dv == 0.0) return std::numeric_limits<double>::infinity();
  return -d2 / dv;
}

}  // namespace periskin::skin
