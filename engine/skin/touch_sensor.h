// TouchSensor: pressure of one skin part from the physics contacts, like iCub's
// compensated skin (/icub/skin/<part>_comp), and contact events clustered per part (the
// information of iCub's skinContactList).
//
// Senses: contact points between the part's body and any other body. Each contact point c
//   with normal force f_c (N; the caller passes impulse / internal step) presses every
//   sensing taxel i within contact_radius of it, with a linear fall-off:
//     pressure_i = clamp(gain * sum_c f_c * (1 - |p_i - p_c| / contact_radius), 0, 255)
//   then (optional realism) + Normal(0, noise_sd), rounded, clamped; dead taxels read 0.
// Frames: taxel positions in the part frame P; contact points are given in W with X_WP.
// Parameters (TouchOptions): contact_radius m (default 0.01, about 1.5 taxel pitches),
//   gain 1/N (default 50: a 0.1 kg ball at rest reads ~49), threshold (a taxel is active
//   above it; default 7, skinManager's addThreshold / vtRF's SKIN_THRES),
//   neighbor_distance m (active taxels closer than this join one contact; default 0.015,
//   skinManager's maxNeighborDist), noise_sd (pressure units, default 0), dead (channel
//   ids that read 0).
// Output (TouchResult): pressure, one value per channel (layout.channels(); channels
//   without a sensing taxel read 0), and events: per connected group of active taxels the
//   taxel ids, centre of pressure (pressure-weighted mean position) and geometric centre in
//   P and W, normal (pressure-weighted mean taxel normal) in P and W, mean pressure, and
//   the total normal force of the contact points whose nearest active taxel is in the
//   group (N).
#pragma once

#include <vector>

#include "engine/core/frames.h"
#include "engine/core/rng.h"
#include "engine/skin/skin_layout.h"

namespace periskin::skin {

struct TouchOptions {
  double contact_radius = 0.01;
  double gain = 50.0;
  double threshold = 7.0;
  double neighbor_distance = 0.015;
  double noise_sd = 0.0;
  std::vector<int> dead;
};

/// A contact point on the part's body: position in W and normal force (N).
struct TouchPoint {
  Vec3 p_W = Vec3::Zero();
  double force = 0.0;
  int other_body = -1;
};

struct ContactEvent {
  std::vector<int> taxels;  ///< ascending ids
  Vec3 cop_P = Vec3::Zero();
  Vec3 cop_W = Vec3::Zero();
  Vec3 geo_center_P = Vec3::Zero();
  Vec3 geo_center_W = Vec3::Zero();
  Vec3 normal_P = Vec3::UnitZ();
  Vec3 normal_W = Vec3::UnitZ();
  double pressure = 0.0;  ///< mean over its taxels, 0..255
  double force = 0.0;     ///< N
  std::vector<int> other_bodies;  ///< ascending body ids touching it
};

struct TouchResult {
  std::vector<double> pressure;
  std::vector<ContactEvent> events;
};

class TouchSensor {
 public:
  TouchSensor(const SkinLayout& layout, TouchOptions options);
  const TouchOptions& options() const { return options_; }

  /// rng: noise source (may be null when noise_sd is 0).
  void sense(const Pose& X_WP, const std::vector<TouchPoint>& points, core::RngStream* rng,
             TouchResult& out) const;

 private:
  TouchOptions options_;
  int channels_ = 0;
  std::vector<int> ids_;
  std::vector<Vec3> p_P_;
  std::vector<Vec3> n_P_;
  std::vector<char> dead_;  ///< per sensing taxel
};

}  // namespace periskin::skin
