#include "plugins/pps/stimulus_geometry.h"

#include <cmath>
#include <limits>

#include "plugins/pps/json_fields.h"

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

nlohmann::json to_json(const GeometryParams& g) {
  const char* shape = g.rf.shape == ReceptiveFieldShape::kNone       ? "none"
                      : g.rf.shape == ReceptiveFieldShape::kCone2014 ? "cone_2014"
                                                                     : "sector_head";
  return {{"convention", g.convention == DistanceConvention::kEuclidean ? "euclidean" : "along_trajectory"},
          {"stimulus_radius_m", g.stimulus_radius_m},
          {"distance_offset_m", g.distance_offset_m},
          {"rf",
           {{"shape", shape},
            {"half_angle_deg", g.rf.half_angle_deg},
            {"near_skin_height_m", g.rf.near_skin_height_m},
            {"near_skin_radius_m", g.rf.near_skin_radius_m},
            {"apex_radius_m", g.rf.apex_radius_m},
            {"d_min_m", g.rf.d_min_m},
            {"d_max_m", g.rf.d_max_m}}}};
}

GeometryParams geometry_params_from_json(const nlohmann::json& j, const std::string& where,
                                         const GeometryParams& base) {
  detail::JsonFields f(j, where);
  GeometryParams g = base;
  std::string s;
  if (f.has("convention")) {
    f.get("convention", s);
    if (s == "euclidean") g.convention = DistanceConvention::kEuclidean;
    else if (s == "along_trajectory") g.convention = DistanceConvention::kAlongTrajectory;
    else f.fail("convention", "\"euclidean\" or \"along_trajectory\"", j.at("convention"));
  }
  f.get("stimulus_radius_m", g.stimulus_radius_m);
  f.get("distance_offset_m", g.distance_offset_m);
  if (f.has("rf")) {
    const auto& jr = f.raw("rf");
    detail::JsonFields r(jr, where + ": rf");
    if (r.has("shape")) {
      r.get("shape", s);
      if (s == "none") g.rf.shape = ReceptiveFieldShape::kNone;
      else if (s == "cone_2014") g.rf.shape = ReceptiveFieldShape::kCone2014;
      else if (s == "sector_head") g.rf.shape = ReceptiveFieldShape::kSectorHead;
      else r.fail("shape", "\"none\", \"cone_2014\" or \"sector_head\"", jr.at("shape"));
    }
    r.get("half_angle_deg", g.rf.half_angle_deg);
    r.get("near_skin_height_m", g.rf.near_skin_height_m);
    r.get("near_skin_radius_m", g.rf.near_skin_radius_m);
    r.get("apex_radius_m", g.rf.apex_radius_m);
    r.get("d_min_m", g.rf.d_min_m);
    r.get("d_max_m", g.rf.d_max_m);
    r.finish();
    if (!(g.rf.half_angle_deg > 0 && g.rf.half_angle_deg < 90))
      throw core::InputError(where + ": rf: half_angle_deg in (0, 90) expected");
    if (!(g.rf.d_min_m < g.rf.d_max_m)) throw core::InputError(where + ": rf: d_min_m < d_max_m expected");
  }
  f.finish();
  return g;
}

}  // namespace periskin::pps
