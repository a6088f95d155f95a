// Distance D and time to contact TTC of a stimulus in a taxel's frame (paper eqs. 1-2),
// the taxel's receptive field (RF) test, and the taxel frame convention of the original
// software.
//
// Inputs: p_TS [m], position of stimulus S in taxel frame T (+z = outward normal);
//         v_TS_T [m/s], its velocity expressed in T (velocities are *rotated* into T, not
//         transformed as points as the original C++ did).
// Conventions (DistanceConvention):
//   kEuclidean (paper eqs. 1-2, original C++):
//       D = sgn(p.z) |p|;  TTC = -sgn(p.v) |p| / |v_d| = -|p|^2 / (p.v)
//       p.v = 0 (static, or moving tangentially) gives TTC = +inf (the C++ returned 0,
//       which made static objects look like imminent contacts).
//   kAlongTrajectory (Matlab Monte Carlo of Figs 2-3):
//       D = z |v| / (-v_z) (distance along the straight path to the skin plane, signed
//       like TTC), TTC = -z / v_z; v_z = 0 gives D = sgn(z) |p| and TTC = +inf.
// Adjustments: stimulus_radius_m >= 0 shifts the point toward the skin (z -= radius), as
// the original did for balls (radius 0.05); distance_offset_m is added to D afterwards
// (a systematic distance error, how the Fig 3 Monte Carlo's -10 cm offset acts).
// RF shapes (ReceptiveFieldShape), all also limited to D in [d_min, d_max]:
//   kNone: only the D range.
//   kCone2014 (2014-15 C++): x^2 + y^2 < (|z| tan(half_angle))^2, or, near the skin
//       (|z| <= near_skin_height_m), x^2 + y^2 < near_skin_radius_m^2. Defaults: 50 deg,
//       0.075 m (= 2 D-bin widths), 0.089 m.
//   kSectorHead (2016+ C++): apex at apex_offset = apex_radius_m / tan(half_angle) behind
//       the skin; |x|, |y| <= tan(half_angle) (apex_offset + |z|) and distance from the
//       apex <= D limit + apex_offset. Default apex_radius_m 0.07 m.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/core/frames.h"

namespace periskin::pps {

enum class DistanceConvention { kEuclidean, kAlongTrajectory };
enum class ReceptiveFieldShape { kNone, kCone2014, kSectorHead };

struct ReceptiveFieldParams {
  ReceptiveFieldShape shape = ReceptiveFieldShape::kCone2014;
  double half_angle_deg = 50.0;
  double near_skin_height_m = 0.075;
  double near_skin_radius_m = 0.089;
  double apex_radius_m = 0.07;
  double d_min_m = -0.10;
  double d_max_m = 0.20;
};

struct GeometryParams {
  DistanceConvention convention = DistanceConvention::kEuclidean;
  double stimulus_radius_m = -1.0;  // < 0: a point (no shift)
  double distance_offset_m = 0.0;
  ReceptiveFieldParams rf;
};

/// JSON form: {"convention": "euclidean"|"along_trajectory", "stimulus_radius_m",
/// "distance_offset_m", "rf": {"shape": "none"|"cone_2014"|"sector_head", "half_angle_deg",
/// "near_skin_height_m", "near_skin_radius_m", "apex_radius_m", "d_min_m", "d_max_m"}}.
nlohmann::json to_json(const GeometryParams& g);
/// Strict (unknown keys and bad values are core::InputError naming `where`).
GeometryParams geometry_params_from_json(const nlohmann::json& j, const std::string& where,
                                         const GeometryParams& base = {});

struct DistanceTtc {
  double d = 0.0;    // [m]
  double ttc = 0.0;  // [s]
};

/// D and TTC of the stimulus (no RF test).
DistanceTtc distance_ttc(const Vec3& p_TS, const Vec3& v_TS_T, const GeometryParams& g = {});

/// True if p_TS (after the radius shift) is inside the receptive field.
bool inside_receptive_field(const Vec3& p_TS, const GeometryParams& g = {});

/// RF test then D and TTC; nullopt when outside the RF or when inputs are not finite.
std::optional<DistanceTtc> stimulus_sample(const Vec3& p_TS, const Vec3& v_TS_T,
                                           const GeometryParams& g = {});

/// The original taxel frame from a normal n: z = n, y = (-n_z/n_x, 0, 1) normalised
/// (n_x -> 1e-8 if 0), x = -(z x y). Returns R_LT (columns x, y, z in the link frame).
Mat3 taxel_frame_from_normal(const Vec3& n_L);

/// p_TS and v_TS_T from the world/link quantities: p_TS = R^T (p_LS - p_LT), v = R^T v_LS.
inline Vec3 position_in_taxel(const Pose& X_LT, const Vec3& p_LS) { return X_LT.inverse() * p_LS; }
inline Vec3 velocity_in_taxel(const Pose& X_LT, const Vec3& v_LS_L) {
  return X_LT.linear().transpose() * v_LS_L;
}

}  // namespace periskin::pps
