#include "plugins/pps/stimulus_geometry.h"

#include <cmath>
#include <limits>

namespace periskin::pps {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

Vec3 shifted(const Vec3& p, const GeometryParams& g) {
  Vec3 q = p;
  if (g.stimulus_radius_m >= 0.0) q.z() -= g.stimulus_radius_m;
  return q;
}
}  // namespace

DistanceTtc distance_ttc(const Vec3& p_TS, const Vec3& v_TS_T, const GeometryParams& g) {
  const Vec3 p = shifted(p_TS, g);
  DistanceTtc out;
  if (g.convention == DistanceConvention::kEuclidean) {
    const double n = p.norm();
    out.d = (p.z() < 0.0 ? -1.0 : 1.0) * n;
    const double pv = p.dot(v_TS_T);
    out.ttc = pv == 0.0 ? kInf : -p.squaredNorm() / pv;
  } else {
    const double vz = v_TS_T.z();
    if (vz == 0.0) {
      out.d = (p.z() < 0.0 ? -1.0 : 1.0) * p.norm();
      out.ttc = kInf;
    } else {
      out.ttc = -p.z() / vz;
      out.d = p.z() * v_TS_T.norm() / (-vz);
    }
  }
  out.d += g.distance_offset_m;
  return out;
}

bool inside_receptive_field(const Vec3& p_TS, const GeometryParams& g) {
  const Vec3 p = shifted(p_TS, g);
  const auto& rf = g.rf;
  const double n = p.norm();
  const double d = (p.z() < 0.0 ? -n : n);
  if (d < rf.d_min_m || d > rf.d_max_m) return false;
  const double r2 = p.x() * p.x() + p.y() * p.y();
  const double az = std::abs(p.z());
  const double tan_a = std::tan(rf.half_angle_deg * kDegToRad);
  switch (rf.shape) {
    case ReceptiveFieldShape::kNone: return true;
    case ReceptiveFieldShape::kCone2014: {
      const double rc = az * tan_a;
      if (r2 < rc * rc) return true;
      return az <= rf.near_skin_height_m && r2 < rf.near_skin_radius_m * rf.near_skin_radius_m;
    }
    case ReceptiveFieldShape::kSectorHead: {
      const double apex = rf.apex_radius_m / tan_a;
      const double a = tan_a * (apex + az);
      if (std::abs(p.x()) > a || std::abs(p.y()) > a) return false;
      const double limit = (p.z() < 0.0 ? std::abs(rf.d_min_m) : rf.d_max_m) + apex;
      return std::hypot(std::sqrt(r2), az + apex) <= limit;
    }
  }
  return false;
}

std::optional<DistanceTtc> stimulus_sample(const Vec3& p_TS, const Vec3& v_TS_T,
                                           const GeometryParams& g) {
  if (!p_TS.allFinite() || !v_TS_T.allFinite()) return std::nullopt;
  if (!inside_receptive_field(p_TS, g)) return std::nullopt;
  return distance_ttc(p_TS, v_TS_T, g);
}

Mat3 taxel_frame_from_normal(const Vec3& n_L) {
  const Vec3 z = n_L.normalized();
  const double nx = z.x() == 0.0 ? 1e-8 : z.x();
  const Vec3 y = Vec3(-z.z() / nx, 0.0, 1.0).normalized();
  const Vec3 x = -(z.cross(y));
  Mat3 R;
  R.col(0) = x;
  R.col(1) = y;
  R.col(2) = z;
  return R;
}

}  // namespace periskin::pps
