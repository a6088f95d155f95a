// Per-skin-part aggregate of taxel activations, the controller's input (the original's
// pps_events_aggreg output): activation-weighted point and normal, and the maximum.
//
// Input: per taxel, its position p_LT [m] and outward normal n_L (unit) in the part's link
// frame L, and its activation in [0, 1].
// Output (PartAggregate), over the taxels whose activation exceeds `threshold`
// (original: 0.59 in 2014, 0.39 in 2015 = the "0.4" of Figs 8-9, 0.2 since 2016):
//   active          false if no taxel exceeds the threshold (the other fields are 0)
//   p_L             sum(a_i p_i) / sum(a_i)                                   [m]
//   n_L             normalised sum(a_i n_i): normals are *rotated* directions (the
//                   original transformed them as points, R n + t)
//   max_activation  max a_i;  num_active  how many exceeded the threshold
// To express the result in another frame: p_W = X_WL p_L, n_W = R_WL n_L.
#pragma once

#include <vector>

#include "engine/core/frames.h"

namespace periskin::pps {

struct TaxelActivation {
  Vec3 p_LT = Vec3::Zero();
  Vec3 n_L = Vec3::UnitZ();
  double activation = 0.0;
};

struct PartAggregate {
  bool active = false;
  Vec3 p_L = Vec3::Zero();
  Vec3 n_L = Vec3::Zero();
  double max_activation = 0.0;
  int num_active = 0;
};

inline constexpr double kAggregateThresholdPaper = 100.0 / 255.0;

PartAggregate aggregate(const std::vector<TaxelActivation>& taxels,
                        double threshold = kAggregateThresholdPaper);

}  // namespace periskin::pps
