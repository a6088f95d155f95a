#include "plugins/controller/activation_target.h"

#include <algorithm>

#include "engine/core/error.h"

namespace periskin::plugins {

ActivationTarget activation_target(const msgs::TaxelActivations& m, double threshold) {
  if (m.p_F.size() != m.activation.size() || m.n_F.size() != m.activation.size()) {
    throw core::InputError("TaxelActivations of part '" + m.part + "': " +
                           std::to_string(m.activation.size()) + " activations but " +
                           std::to_string(m.p_F.size()) + " positions and " +
                           std::to_string(m.n_F.size()) + " normals");
  }
  ActivationTarget t;
  double sum = 0.0;
  Vec3 p = Vec3::Zero(), n = Vec3::Zero();
  for (size_t i = 0; i < m.activation.size(); ++i) {
    const double a = m.activation[i];
    if (!(a > threshold)) continue;
    sum += a;
    p += a * m.p_F[i];
    n += a * m.n_F[i];
    t.max_activation = std::max(t.max_activation, a);
    ++t.taxels;
  }
  if (t.taxels == 0 || sum <= 0.0 || n.norm() < 1e-9) return t;
  t.valid = true;
  t.p_F = p / sum;
  t.n_F = n.normalized();
  return t;
}

}  // namespace periskin::plugins
