// pps_compare: at the end of a run, compares the representations two PPS learners learned
// (e.g. one from ground-truth stimuli, one from visually estimated ones, paper Fig 8: the
// visual learner's regression offset shows the vision error).
//
// Reads (Finish phase, after the learners saved their models: give it a priority above
// theirs): reference_model / compare_model (model files, relative to the output folder),
// parts reference_part / compare_part (the same skin layout under two part names).
// Measures, over the representative taxels that have at least min_samples samples in both
// models ("taxels with data"):
//   mean_abs_activation_difference: mean over those taxels of the mean |a_ref - a_cmp| of the
//     smoothed activations (eqs. 3-5) on a grid_d x grid_ttc grid over the representation's
//     D x TTC range (node centres);
//   max_abs_activation_difference: the largest per-taxel mean;
//   mean_abs_estimate_difference: mean |r_ref - r_cmp| of the eq. 3 bin estimates over the
//     bins with samples in both;
//   regression offsets (offset_analysis.h defaults) of both parts: reference_offset_m and
//     compare_offset_m (mean over valid taxels) and offset_difference_m = compare - reference,
//     also per taxel.
// Output: summary.json plugins.<instance> (and <instance>.json in the output folder).
// Parameters: reference_model, compare_model (string, required), reference_part,
//   compare_part (string, required), min_samples (int, 1), grid_d (int, 32), grid_ttc (16).
#include <cmath>
#include <fstream>

#include "engine/core/error.h"
#include "engine/core/atomic_file.h"
#include "engine/plugin/registry.h"
#include "plugins/pps/model_file.h"
#include "plugins/pps/offset_analysis.h"

namespace periskin::plugins {

class PpsComparePlugin : public plugin::Plugin {
 public:
  static plugin::Schema schema() {
    using plugin::ParamType;
    plugin::Schema s;
    s.add("reference_model", ParamType::kString, "model file of the reference learner (relative: in the output folder)");
    s.add("compare_model", ParamType::kString, "model file of the compared learner (relative: in the output folder)");
    s.add("reference_part", ParamType::kString, "skin part in the reference model");
    s.add("compare_part", ParamType::kString, "skin part in the compared model");
    s.add("min_samples", ParamType::kInt, "a taxel has data with at least this many samples").range(1, 1e9).def(1);
    s.add("grid_d", ParamType::kInt, "activation grid nodes over D").range(2, 10000).def(32);
    s.add("grid_ttc", ParamType::kInt, "activation grid nodes over TTC").range(1, 10000).def(16);
    return s;
  }

  void configure(plugin::ConfigureContext& ctx) override {
    const auto& P = ctx.params();
    auto path = [&](const std::string& key) {
      std::filesystem::path p = P.get_string(key);
      if (p.empty()) P.fail(key, "a model file name");
      return p.is_relative() ? ctx.output_dir() / p : p;
    };
    reference_model_ = path("reference_model");
    compare_model_ = path("compare_model");
    reference_part_ = P.get_string("reference_part");
    compare_part_ = P.get_string("compare_part");
    min_samples_ = static_cast<std::uint64_t>(P.get_int("min_samples"));
    grid_d_ = static_cast<int>(P.get_int("grid_d"));
    grid_ttc_ = static_cast<int>(P.get_int("grid_ttc"));
  }

  void finish(plugin::FinishContext& ctx) override {
    for (const auto& f : {reference_model_, compare_model_}) {
      if (!std::filesystem::exists(f)) {
        throw core::InputError("pps_compare: model file '" + f.string() +
                               "' does not exist (give this block a priority above the learners')");
      }
    }
    const pps::PpsModel ref = pps::load_model(reference_model_), cmp = pps::load_model(compare_model_);
    const int pr = ref.part_index(reference_part_), pc = cmp.part_index(compare_part_);
    if (pr < 0) throw core::InputError("pps_compare: no part '" + reference_part_ + "' in " + reference_model_.string());
    if (pc < 0) throw core::InputError("pps_compare: no part '" + compare_part_ + "' in " + compare_model_.string());
    const auto& rp = ref.params();
    const bool two_d = rp.modality == pps::Modality::kDistanceTtc;
    const auto offsets_ref = pps::model_offsets(ref), offsets_cmp = pps::model_offsets(cmp);
    auto offset_of = [](const std::vector<pps::TaxelOffset>& all, const std::string& part, int id) {
      for (const auto& o : all) {
        if (o.part == part && o.taxel_id == id) return o;
      }
      return pps::TaxelOffset{};
    };
    nlohmann::json taxels = nlohmann::json::object();
    double sum_act = 0, max_act = 0, sum_est = 0, sum_off_ref = 0, sum_off_cmp = 0;
    int n = 0, n_est_bins = 0, n_off = 0;
    const auto& part_ref = ref.parts()[pr];
    const auto& part_cmp = cmp.parts()[pc];
    for (size_t i = 0; i < part_ref.taxels.size(); ++i) {
      const auto& tr = part_ref.taxels[i];
      const int j = part_cmp.index_of(tr.id);
      if (j < 0) continue;
      const auto& tc = part_cmp.taxels[static_cast<size_t>(j)];
      const auto samples = [](const pps::TaxelHistogram& h) { return h.total_positive() + h.total_negative(); };
      if (samples(tr.histogram) < min_samples_ || samples(tc.histogram) < min_samples_) continue;
      double act = 0;
      const int nt = two_d ? grid_ttc_ : 1;
      for (int a = 0; a < grid_d_; ++a) {
        const double d = rp.d_min_m + (a + 0.5) * (rp.d_max_m - rp.d_min_m) / grid_d_;
        for (int b = 0; b < nt; ++b) {
          const double ttc = rp.ttc_min_s + (b + 0.5) * (rp.ttc_max_s - rp.ttc_min_s) / nt;
          act += std::abs(ref.activation(pr, static_cast<int>(i), d, ttc) - cmp.activation(pc, j, d, ttc));
        }
      }
      act /= grid_d_ * nt;
      double est = 0;
      int bins = 0;
      for (int b = 0; b < tr.histogram.size(); ++b) {
        if (tr.histogram.positive(b) + tr.histogram.negative(b) == 0) continue;
        if (tc.histogram.positive(b) + tc.histogram.negative(b) == 0) continue;
        est += std::abs(tr.histogram.estimate(b) - tc.histogram.estimate(b));
        ++bins;
      }
      const pps::TaxelOffset o_r = offset_of(offsets_ref, reference_part_, tr.id);
      const pps::TaxelOffset o_c = offset_of(offsets_cmp, compare_part_, tr.id);
      nlohmann::json t = {{"mean_abs_activation_difference", act},
                          {"samples_reference", samples(tr.histogram)},
                          {"samples_compare", samples(tc.histogram)}};
      if (o_r.valid && o_c.valid) {
        t["reference_offset_m"] = o_r.offset_m;
        t["compare_offset_m"] = o_c.offset_m;
        t["offset_difference_m"] = o_c.offset_m - o_r.offset_m;
        sum_off_ref += o_r.offset_m;
        sum_off_cmp += o_c.offset_m;
        ++n_off;
      }
      taxels[std::to_string(tr.id)] = t;
      sum_act += act;
      max_act = std::max(max_act, act);
      sum_est += est;
      n_est_bins += bins;
      ++n;
    }
    result_ = {{"reference_model", reference_model_.filename().string()},
               {"compare_model", compare_model_.filename().string()},
               {"reference_part", reference_part_},
               {"compare_part", compare_part_},
               {"taxels_compared", n},
               {"mean_abs_activation_difference", n ? sum_act / n : 0.0},
               {"max_abs_activation_difference", max_act},
               {"mean_abs_estimate_difference", n_est_bins ? sum_est / n_est_bins : 0.0},
               {"taxels_with_offsets", n_off},
               {"reference_offset_m", n_off ? sum_off_ref / n_off : 0.0},
               {"compare_offset_m", n_off ? sum_off_cmp / n_off : 0.0},
               {"offset_difference_m", n_off ? (sum_off_cmp - sum_off_ref) / n_off : 0.0},
               {"taxels", taxels}};
    core::write_file_atomic(ctx.output_dir() / (ctx.instance_name() + ".json"), result_.dump(2) + "\n");
  }

  nlohmann::json summary() const override { return result_; }

 private:
  std::filesystem::path reference_model_, compare_model_;
  std::string reference_part_, compare_part_;
  std::uint64_t min_samples_ = 1;
  int grid_d_ = 32, grid_ttc_ = 16;
  nlohmann::json result_ = nlohmann::json::object();
};

PERISKIN_PLUGIN(PpsComparePlugin, "pps_compare",
                "compares two learned PPS representations (activation difference, regression offsets)")

}  // namespace periskin::plugins
