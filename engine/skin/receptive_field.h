// A taxel's receptive field (RF): the cone around its outward normal (+z of the taxel frame
// T) with apex at the taxel, half-angle half_angle and length range, sampled by rays.
//
// Parameters (defaults per the original PPS software, see docs of plugins/skin):
//   half_angle  rad  cone half-angle from the normal; default 50 deg (the 2014-15 vtRF
//                    check x^2 + y^2 < (z / tan 40 deg)^2)
//   range       m    how far the RF reaches from the taxel; default 0.2 (D limit)
//   rays        -    rays per taxel: 1 = along the normal only; n > 1 = the normal plus
//                    n - 1 directions spread evenly over the cone's solid angle (a
//                    Fibonacci spiral on the spherical cap, the last on its rim)
// contains(p_T): the point lies in the cone: z > 0, |p| <= range and angle(p, z) <= half_angle.
// Output: ray_directions() unit vectors in T, ray 0 = +z.
#pragma once

#include <cmath>
#include <vector>

#include "engine/core/frames.h"

namespace periskin::skin {

struct ReceptiveField {
  double half_angle = 50.0 * M_PI / 180.0;
  double range = 0.2;
  int rays = 1;

  bool contains(const Vec3& p_T) const {
    const double n = p_T.norm();
    return p_T.z() > 0.0 && n <= range && p_T.z() >= n * std::cos(half_angle);
  }

  std::vector<Vec3> ray_directions() const {
    std::vector<Vec3> out{Vec3::UnitZ()};
    const int m = rays - 1;
    const double golden = M_PI * (3.0 - std::sqrt(5.0));
    const double c_min = std::cos(half_angle);
    for (int i = 1; i <= m; ++i) {
      // Equal solid angle per ray: cos(polar) uniform in [cos(half_angle), 1].
      const double c = 1.0 - (1.0 - c_min) * static_cast<double>(i) / m;
      const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
      const double phi = golden * i;
      out.emplace_back(s * std::cos(phi), s * std::sin(phi), c);
    }
    return out;
  }
};

}  // namespace periskin::skin
