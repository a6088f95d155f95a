#include "plugins/pps/aggregate.h"

#include <algorithm>

namespace periskin::pps {

PartAggregate aggregate(const std::vector<TaxelActivation>& taxels, double threshold) {
  PartAggregate out;
  double w = 0.0;
  Vec3 p = Vec3::Zero(), n = Vec3::Zero();
  for (const auto& t : taxels) {
    if (!(t.activation > threshold)) continue;
    ++out.num_active;
    w += t.activation;
    p += t.activation * t.p_LT;
    n += t.activation * t.n_L;
    out.max_activation = std::max(out.max_activation, t.activation);
  }
  if (out.num_active == 0 || !(w > 0.0)) return PartAggregate{};
  out.active = true;
  out.p_L = p / w;
  const double nn = n.norm();
  out.n_L = nn > 0.0 ? Vec3(n / nn) : Vec3::Zero();
  return out;
}

}  // namespace periskin::pps
