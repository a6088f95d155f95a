// Eq. 6 of Roncone et al. (2016): the point P and direction N that the avoidance/reaching
// controller moves, from the PPS activations of one skin part.
//
// Over the taxels i whose activation a_i exceeds the threshold (a_i > threshold):
//   P = sum a_i p_i / sum a_i,   N = normalize(sum a_i n_i)
// in the part's attachment frame F. (The paper writes the sums with 1/k; the
// activation-weighted mean used here is the point among the taxels that the paper's
// description means — dividing a position by k instead of sum a_i would pull P towards the
// frame origin — and N's direction is the same either way.)
#pragma once

#include "engine/bus/msgs/taxel_activations.h"
#include "engine/core/frames.h"

namespace periskin::plugins {

struct ActivationTarget {
  bool valid = false;        ///< some taxel is above threshold and N is defined
  Vec3 p_F = Vec3::Zero();   ///< P in F (m)
  Vec3 n_F = Vec3::Zero();   ///< N in F (unit)
  double max_activation = 0.0;
  int taxels = 0;            ///< taxels above threshold
};

/// Throws core::InputError when the message's arrays have different lengths.
ActivationTarget activation_target(const msgs::TaxelActivations& m, double threshold);

}  // namespace periskin::plugins
