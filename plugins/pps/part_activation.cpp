#include "plugins/pps/part_activation.h"

#include "engine/core/error.h"

namespace periskin::pps {

void part_activations(const PpsModel& model, int part_index, const std::vector<Pose>& X_LT,
                      const std::vector<Stimulus>& stimuli, const GeometryParams& geometry,
                      std::vector<double>& activations,
                      std::vector<std::optional<DistanceTtc>>* samples) {
  const auto& part = model.parts().at(part_index);
  const size_t n = part.taxels.size();
  if (X_LT.size() != n)
    throw core::Error("part_activations: " + std::to_string(X_LT.size()) + " taxel poses for " +
                      std::to_string(n) + " representatives of part '" + part.name + "'");
  activations.assign(n, 0.0);
  if (samples) samples->assign(n, std::nullopt);
  for (size_t k = 0; k < n; ++k) {
    const Mat3 R_TL = X_LT[k].linear().transpose();
    const Vec3 p_LT = X_LT[k].translation();
    double best = -1.0;
    for (const auto& s : stimuli) {
      const Vec3 p_TS = R_TL * (s.p_LS - p_LT);
      const Vec3 v_TS_T = R_TL * s.v_LS_L;
      const auto dt = stimulus_sample(p_TS, v_TS_T, geometry);
      if (!dt) continue;
      const double a = model.activation(part_index, static_cast<int>(k), dt->d, dt->ttc);
      if (a > best) {
        best = a;
        if (samples) (*samples)[k] = dt;
      }
    }
    activations[k] = best > 0.0 ? best : 0.0;
  }
}

}  // namespace periskin::pps
