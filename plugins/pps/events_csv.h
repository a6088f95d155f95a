// Recorded stimulus trajectories (events CSV) and offline learning from them, plus the
// histogram CSV written next to a learned model.
//
// Events CSV: header then one row per sample, SI units, in one taxel's frame T:
//   event,t,x,y,z,vx,vy,vz,touched
//   event    integer id; the rows of an event are contiguous, t non-decreasing [s]
//   x,y,z    p_TS [m];  vx,vy,vz  v_TS_T [m/s]
//   touched  1 on every row of an event that ended in a contact on this taxel, 0 on every
//            row of an event that ended in a contact elsewhere on the same skin part
// Columns may come in any order; missing, unknown or duplicated columns, wrong field
// counts, non-numbers, NaN/inf, a touched value other than 0/1 or changing within an
// event, and time going backwards are core::InputError "file:line: ...".
// Histogram CSV: taxel,d_bin,ttc_bin,d_lo,d_hi,ttc_lo,ttc_hi,positive,negative (one row
// per bin, D-major; [m], [s]; "taxel" is the id, prefixed "part/" if the model has
// several parts).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/core/frames.h"
#include "plugins/pps/learning_rule.h"
#include "plugins/pps/pps_model.h"
#include "plugins/pps/stimulus_geometry.h"

namespace periskin::pps {

struct TrajectorySample {
  double t = 0.0;
  Vec3 p_TS = Vec3::Zero();
  Vec3 v_TS_T = Vec3::Zero();
};

struct StimulusEvent {
  int64_t id = 0;
  bool touched = false;
  std::vector<TrajectorySample> samples;
};

std::vector<StimulusEvent> parse_events_csv(const std::string& text, const std::string& where);
std::vector<StimulusEvent> read_events_csv(const std::filesystem::path& path);
std::string events_to_csv(const std::vector<StimulusEvent>& events);

/// A model with one part "taxel" holding one representative, id 0 (the single-taxel
/// case of the events CSV and the Monte Carlo).
PpsModel make_single_taxel_model(const RepresentationParams& params = {});

struct OfflineLearnStats {
  int events = 0;
  int positive_events = 0;
  int negative_events = 0;
  int untrained_events = 0;       // too few buffered samples (min_buffered_samples)
  uint64_t samples = 0;
  uint64_t samples_outside_rf = 0;
  uint64_t positive_samples = 0;  // counted in the histogram
  uint64_t negative_samples = 0;
};
nlohmann::json to_json(const OfflineLearnStats& s);

/// Plays every event through a PpsLearner on representative `taxel_index` of part
/// `part_index`: each row is observed (RF test, D, TTC), and the event ends in a contact
/// at its last sample's time, touching that representative if `touched`.
OfflineLearnStats learn_events(PpsModel& model, const std::vector<StimulusEvent>& events,
                               const LearnerParams& learner = {},
                               const GeometryParams& geometry = {}, int part_index = 0,
                               int taxel_index = 0);

std::string histograms_csv(const PpsModel& model);

}  // namespace periskin::pps
