#include "plugins/pps/learning_rule.h"

#include <algorithm>
#include <cmath>

#include "engine/core/error.h"
#include "plugins/pps/json_fields.h"

namespace periskin::pps {

LearnerParams LearnerParams::original_2014() {
  LearnerParams p;
  p.buffer_window_s = 5.0;
  p.buffer_max_samples = 100;
  p.min_buffered_samples = 21;
  p.idle_clear_s = 2.0;
  return p;
}

void LearnerParams::validate(const std::string& where) const {
  auto bad = [&](const std::string& what) { throw core::InputError(where + ": " + what); };
  if (!std::isfinite(buffer_window_s) || !(buffer_window_s > 0.0)) bad("buffer_window_s > 0 expected");
  if (buffer_max_samples < 0) bad("buffer_max_samples >= 0 expected");
  if (min_buffered_samples < 0) bad("min_buffered_samples >= 0 expected");
  if (!std::isfinite(idle_clear_s) || idle_clear_s < 0.0) bad("idle_clear_s >= 0 expected");
  if (!std::isfinite(contact.pressure_threshold)) bad("contact.pressure_threshold finite expected");
  if (contact.min_taxels < 1) bad("contact.min_taxels >= 1 expected");
}

nlohmann::json to_json(const LearnerParams& p) {
  return {{"buffer_window_s", p.buffer_window_s},
          {"buffer_max_samples", p.buffer_max_samples},
          {"min_buffered_samples", p.min_buffered_samples},
          {"idle_clear_s", p.idle_clear_s},
          {"learning_enabled", p.learning_enabled},
          {"contact",
           {{"pressure_threshold", p.contact.pressure_threshold},
            {"min_taxels", p.contact.min_taxels}}}};
}

LearnerParams learner_params_from_json(const nlohmann::json& j, const std::string& where,
                                       const LearnerParams& base) {
  detail::JsonFields f(j, where);
  LearnerParams p = base;
  f.get("buffer_window_s", p.buffer_window_s);
  f.get("buffer_max_samples", p.buffer_max_samples);
  f.get("min_buffered_samples", p.min_buffered_samples);
  f.get("idle_clear_s", p.idle_clear_s);
  f.get("learning_enabled", p.learning_enabled);
  if (f.has("contact")) {
    detail::JsonFields c(f.raw("contact"), where + ": contact");
    c.get("pressure_threshold", p.contact.pressure_threshold);
    c.get("min_taxels", p.contact.min_taxels);
    c.finish();
  }
  f.finish();
  p.validate(where);
  return p;
}

PpsLearner::PpsLearner(PpsModel& model, const LearnerParams& params)
    : model_(model), params_(params) {
  params_.validate();
  sync_shape();
}

void PpsLearner::sync_shape() {
  buffers_.resize(model_.parts().size());
  for (size_t i = 0; i < buffers_.size(); ++i) buffers_[i].resize(model_.parts()[i].taxels.size());
}

void PpsLearner::observe(int part_index, int taxel_index, double t, double d, double ttc) {
  if (!params_.learning_enabled) return;
  if (!std::isfinite(t) || std::isnan(d) || std::isnan(ttc)) return;
  sync_shape();
  auto& buf = buffers_.at(part_index).at(taxel_index);
  if (params_.idle_clear_s > 0.0 && !buf.empty() && t - buf.back().t > params_.idle_clear_s)
    buf.clear();
  buf.push_back({t, d, ttc});
  while (!buf.empty() && buf.front().t < t - params_.buffer_window_s) buf.pop_front();
  if (params_.buffer_max_samples > 0)
    while (static_cast<int>(buf.size()) > params_.buffer_max_samples) buf.pop_front();
}

bool PpsLearner::observe(int part_index, int taxel_index, double t, const Vec3& p_TS,
                         const Vec3& v_TS_T, const GeometryParams& geometry) {
  const auto s = stimulus_sample(p_TS, v_TS_T, geometry);
  if (!s) return false;
  observe(part_index, taxel_index, t, s->d, s->ttc);
  return true;
}

std::optional<LearningEvent> PpsLearner::on_contact(int part_index, double t,
                                                    const std::vector<int>& touched) {
  if (!params_.learning_enabled) return std::nullopt;
  sync_shape();
  PartModel& part = model_.parts().at(part_index);
  auto& bufs = buffers_.at(part_index);
  const double t0 = t - params_.buffer_window_s;
  auto in_window = [&](const StimulusSample& s) { return s.t >= t0 && s.t <= t; };

  size_t largest = 0;
  for (const auto& b : bufs)
    largest = std::max<size_t>(largest, std::count_if(b.begin(), b.end(), in_window));
  if (largest < static_cast<size_t>(params_.min_buffered_samples)) return std::nullopt;

  LearningEvent ev;
  ev.part_index = part_index;
  ev.part = part.name;
  ev.t = t;
  const auto& rp = model_.params();
  for (size_t k = 0; k < part.taxels.size(); ++k) {
    TaxelRepresentation& tx = part.taxels[k];
    const bool positive = std::find(touched.begin(), touched.end(), tx.id) != touched.end();
    uint64_t n = 0;
    for (const auto& s : bufs[k]) {
      if (!in_window(s)) continue;
      const bool counted = positive ? tx.histogram.add_positive(s.d, s.ttc, rp)
                                    : tx.histogram.add_negative(s.d, s.ttc, rp);
      n += counted ? 1 : 0;
    }
    if (positive) {
      ev.positive_taxels.push_back(tx.id);
      ev.positive_samples += n;
    } else if (!bufs[k].empty()) {
      ev.negative_taxels.push_back(tx.id);
      ev.negative_samples += n;
    }
    bufs[k].clear();
  }
  return ev;
}

std::optional<LearningEvent> PpsLearner::on_skin_contact(int part_index, double t,
                                                         double pressure,
                                                         const std::vector<int>& physical) {
  if (!(pressure > params_.contact.pressure_threshold)) return std::nullopt;
  if (static_cast<int>(physical.size()) < params_.contact.min_taxels) return std::nullopt;
  const PartModel& part = model_.parts().at(part_index);
  std::vector<int> reps;
  for (int id : physical) {
    const int r = part.representative_of(id);
    if (r >= 0 && part.index_of(r) >= 0 && std::find(reps.begin(), reps.end(), r) == reps.end())
      reps.push_back(r);
  }
  if (reps.empty()) return std::nullopt;
  return on_contact(part_index, t, reps);
}

void PpsLearner::clear_buffers() {
  for (auto& p : buffers_)
    for (auto& b : p) b.clear();
}

void PpsLearner::reset(bool reset_model) {
  clear_buffers();
  if (reset_model) model_.reset_counts();
}

}  // namespace periskin::pps
