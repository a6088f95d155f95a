// Single-taxel Monte Carlo model (paper "Monte Carlo simulation of a single taxel",
// Fig 15; Figs 2-3): a virtual taxel on a flat skin slab (z = 0, +z outward, taxel at the
// origin) with three neighbouring virtual taxels, and a "shower" of objects thrown from a
// start zone toward landing points Gaussian around the taxel, at constant speed, sampled
// every sample_period_s, optionally with Gaussian measurement noise and a systematic
// offset. Pure library, seeded through core::RngStream(seed, "pps/montecarlo").
//
// Parameters (SI; "paper" = the paper's text, "measured" = measured from the original
// data Fig2.mat / Fig3.mat, reference/pps-algorithm.md section 4):
//   num_objects                 500 (both)
//   start_distance_{min,max}_m  |p_start| uniform in [0.25, 0.30] (measured)
//   start_polar_max_deg         polar angle from the normal uniform in [0, 45] (measured)
//   landing                     kHalfNormalRadius (measured: radius ~ half-normal, uniform
//                               azimuth) or kGaussianPerAxis (paper: x, y ~ N(0, sigma))
//   landing_sigma_m             0.025 (measured) / 0.05 (paper)
//   speed_{min,max}_mps         uniform; [0.05, 0.07] (measured Fig 2), [0.02, 0.12]
//                               (measured Fig 3), [0.05, 0.15] (paper)
//   sample_period_s             0.05 (both)
//   max_samples                 keep the last N samples of each object; 100 (measured),
//                               0 = all
//   taxel_radius_m              0.00235 (the physical taxel; informative)
//   positive_radius_m           0.02: a landing within it is a positive (the virtual taxel)
//   neighbour_distance_m        0.04: centres of the three neighbours, at azimuths 0, 120,
//   neighbour_radius_m          240 deg, each a disc of 0.02 m
//   misses_are_negative         true: landings on none of the four count as negatives
//                               (the original data: every object was positive or negative)
//   position_noise_sd_m         per axis, per sample; 0.001 (measured, both figures)
//   velocity_noise_sd_mps       per axis, per sample; 0 (Fig 2), 0.01 (Fig 3)
//   offset_m                    systematic error, Fig 3: (0, 0, -0.1)
//   offset_mode                 kDistance: the learner adds offset_m.z to D (what
//                               reproduces Fig 3; montecarlo_geometry() sets it);
//                               kPosition: added to every measured position
// Output: one McObject per throw, samples in the taxel frame, t = 0 at the start; the
// last sample is the last one before the landing.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/core/frames.h"
#include "plugins/pps/events_csv.h"
#include "plugins/pps/stimulus_geometry.h"

namespace periskin::pps {

enum class LandingModel { kHalfNormalRadius, kGaussianPerAxis };
enum class OffsetMode { kDistance, kPosition };
enum class McOutcome { kPositive, kNeighbour, kMiss };

struct MonteCarloParams {
  int num_objects = 500;
  double start_distance_min_m = 0.25;
  double start_distance_max_m = 0.30;
  double start_polar_max_deg = 45.0;
  LandingModel landing = LandingModel::kHalfNormalRadius;
  double landing_sigma_m = 0.025;
  double speed_min_mps = 0.05;
  double speed_max_mps = 0.07;
  double sample_period_s = 0.05;
  int max_samples = 100;
  double taxel_radius_m = 0.00235;
  double positive_radius_m = 0.02;
  double neighbour_distance_m = 0.04;
  double neighbour_radius_m = 0.02;
  bool misses_are_negative = true;
  double position_noise_sd_m = 0.0;
  double velocity_noise_sd_mps = 0.0;
  Vec3 offset_m = Vec3::Zero();
  OffsetMode offset_mode = OffsetMode::kDistance;
  DistanceConvention convention = DistanceConvention::kEuclidean;

  /// Fig 2 as measured from the original data (1 mm position noise, exact velocity).
  static MonteCarloParams fig2();
  /// Fig 3 as measured: wider speeds, 1 mm + 1 cm/s noise, -10 cm systematic offset.
  static MonteCarloParams fig3();
  /// The paper's text: landing N(0, 5 cm) per axis, speeds 5-15 cm/s, no noise.
  static MonteCarloParams paper();
  void validate(const std::string& where = "pps montecarlo") const;
};

nlohmann::json to_json(const MonteCarloParams& p);
/// Strict: the keys of to_json(); unknown keys and invalid values are core::InputError.
MonteCarloParams montecarlo_params_from_json(const nlohmann::json& j, const std::string& where,
                                             const MonteCarloParams& base = {});

struct McObject {
  int index = 0;
  McOutcome outcome = McOutcome::kMiss;
  int neighbour = -1;           // 0..2 for kNeighbour
  Vec3 start = Vec3::Zero();    // true start point [m]
  Vec3 landing = Vec3::Zero();  // true landing point on z = 0 [m]
  double speed_mps = 0.0;
  double contact_time_s = 0.0;
  std::vector<TrajectorySample> samples;  // measured
};

std::vector<McObject> generate_montecarlo(const MonteCarloParams& p, uint64_t seed);

/// Events for learn_events(): positives touched, neighbour landings (and misses if
/// misses_are_negative) untouched; other misses are left out.
std::vector<StimulusEvent> montecarlo_events(const std::vector<McObject>& objects,
                                             const MonteCarloParams& p);
/// The learning geometry of the Monte Carlo: no cone (the start zone is inside the RF),
/// the convention of `p`, and the systematic D offset in kDistance mode.
GeometryParams montecarlo_geometry(const MonteCarloParams& p);

}  // namespace periskin::pps
