// The paper's learning rule ("Data collection for learning"), independent of any bus.
//
// Per representative taxel, a buffer of recent stimulus samples (t [s], D [m], TTC [s])
// that lay inside its receptive field. On a contact event on a skin part:
//   1. every touched representative gets its buffered samples as positive examples;
//   2. every other representative of the same part gets its buffered samples as negative
//      examples; other parts are not updated.
// Only samples with t in [t_contact - buffer_window_s, t_contact] are used. After
// training the part's buffers are cleared (original behaviour).
// Parameters (LearnerParams, SI):
//   buffer_window_s      paper 3.0 s; original 5.0 s (100 samples at 50 ms)
//   buffer_max_samples   cap per taxel, 0 = none; original 100 (2014), 80 (2015+)
//   min_buffered_samples a contact trains only if some buffer of the part holds at least
//                        this many samples; paper 1; original 21 ("> 20")
//   idle_clear_s         a taxel's buffer is cleared when no sample came for this long;
//                        0 = off; original 2.0 s
//   contact              ContactCriteria for raw skin contacts (on_skin_contact):
//     pressure_threshold  contact pressure must exceed it; original 7 (skin units 0-255)
//     min_taxels          at least this many active taxels; original 3 ("> 2")
// Learning can be switched off (exploitation: nothing is buffered or counted) and reset
// (buffers cleared, and with reset_model the model's counts too).
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "plugins/pps/pps_model.h"
#include "plugins/pps/stimulus_geometry.h"

namespace periskin::pps {

struct ContactCriteria {
  double pressure_threshold = 7.0;
  int min_taxels = 3;
};

struct LearnerParams {
  double buffer_window_s = 3.0;
  int buffer_max_samples = 0;
  int min_buffered_samples = 1;
  double idle_clear_s = 0.0;
  bool learning_enabled = true;
  ContactCriteria contact;

  /// The 2014-15 robot software: 5 s / 100 samples, > 20 samples, 2 s idle clear.
  static LearnerParams original_2014();
  void validate(const std::string& where = "pps learner params") const;
};

nlohmann::json to_json(const LearnerParams& p);
LearnerParams learner_params_from_json(const nlohmann::json& j, const std::string& where,
                                       const LearnerParams& base = {});

struct StimulusSample {
  double t = 0.0;    // [s]
  double d = 0.0;    // [m]
  double ttc = 0.0;  // [s]
};

/// What one contact taught (for the bus's learning-event topic and for logs).
struct LearningEvent {
  int part_index = -1;
  std::string part;
  double t = 0.0;
  std::vector<int> positive_taxels;  // representative ids that got positives
  std::vector<int> negative_taxels;  // representative ids that got negatives
  uint64_t positive_samples = 0;     // samples counted (inside the histogram ranges)
  uint64_t negative_samples = 0;
};

class PpsLearner {
 public:
  explicit PpsLearner(PpsModel& model, const LearnerParams& params = {});

  const LearnerParams& params() const { return params_; }
  PpsModel& model() { return model_; }

  /// Buffers one sample for representative `taxel_index` of part `part_index`.
  void observe(int part_index, int taxel_index, double t, double d, double ttc);
  /// Computes the sample from p_TS / v_TS_T (RF test and D, TTC); false if outside the RF.
  bool observe(int part_index, int taxel_index, double t, const Vec3& p_TS, const Vec3& v_TS_T,
               const GeometryParams& geometry);

  /// A contact on part `part_index` at time t touching the given representative ids
  /// (ids not in the part are ignored). Returns what was learned, or nullopt when learning
  /// is off or no buffer holds min_buffered_samples.
  std::optional<LearningEvent> on_contact(int part_index, double t,
                                          const std::vector<int>& touched_representatives);
  /// A raw skin contact: applies ContactCriteria and maps physical ids through the part's
  /// taxel_to_repr; nullopt when the criteria fail or no representative is touched.
  std::optional<LearningEvent> on_skin_contact(int part_index, double t, double pressure,
                                               const std::vector<int>& physical_taxels);

  void set_learning_enabled(bool on) { params_.learning_enabled = on; }
  bool learning_enabled() const { return params_.learning_enabled; }
  void clear_buffers();
  /// Clears the buffers; with reset_model also every count of the model.
  void reset(bool reset_model = true);
  const std::deque<StimulusSample>& buffer(int part_index, int taxel_index) const {
    return buffers_.at(part_index).at(taxel_index);
  }

 private:
  void sync_shape();
  PpsModel& model_;
  LearnerParams params_;
  std::vector<std::vector<std::deque<StimulusSample>>> buffers_;
};

}  // namespace periskin::pps
