// Activations of all representatives of a skin part for the stimuli seen now: the
// per-step work of the (coming) engine plugin, as a library function.
//
// Inputs: X_LT[k], the pose of representative k's taxel frame in the part's link frame L
// (+z outward normal; same order as PartModel::taxels); the stimuli as p_LS [m] and
// v_LS_L [m/s] in L. For each representative and stimulus: p_TS = X_LT^-1 p_LS,
// v_TS_T = R_LT^T v_LS_L (rotation only), the RF test and D, TTC (GeometryParams), then
// the activation; a representative's activation is the maximum over the stimuli (the
// original's rule), 0 when no stimulus is inside its RF.
// Output: activations[k] in [0, 1]; optionally the (D, TTC) samples inside the RF, for the
// learner's buffers (one per representative: the stimulus that gave the maximum).
#pragma once

#include <optional>
#include <vector>

#include "engine/core/frames.h"
#include "plugins/pps/pps_model.h"
#include "plugins/pps/stimulus_geometry.h"

namespace periskin::pps {

struct Stimulus {
  Vec3 p_LS = Vec3::Zero();
  Vec3 v_LS_L = Vec3::Zero();
};

void part_activations(const PpsModel& model, int part_index, const std::vector<Pose>& X_LT,
                      const std::vector<Stimulus>& stimuli, const GeometryParams& geometry,
                      std::vector<double>& activations,
                      std::vector<std::optional<DistanceTtc>>* samples = nullptr);

}  // namespace periskin::pps
