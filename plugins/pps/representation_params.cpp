#include "plugins/pps/representation_params.h"

#include <cmath>

#include "engine/core/error.h"
#include "plugins/pps/json_fields.h"

namespace periskin::pps {

RepresentationParams RepresentationParams::paper() { return RepresentationParams{}; }

RepresentationParams RepresentationParams::original_2014() {
  RepresentationParams p;
  p.ttc_max_s = 1.2;
  p.sigma_factor = 0.75;
  p.kernel_placement = KernelPlacement::kBinStart;
  p.normalization = Normalization::kGridMax;
  p.normalizer_grid_refine = 2;
  return p;
}

RepresentationParams RepresentationParams::original_head_2d() {
  RepresentationParams p = original_2014();
  p.sigma_factor = 1.0;
  return p;
}

RepresentationParams RepresentationParams::distance_only() {
  RepresentationParams p;
  p.modality = Modality::kDistanceOnly;
  p.d_bins = 20;
  p.ttc_bins = 1;
  return p;
}

void RepresentationParams::validate(const std::string& where) const {
  auto bad = [&](const std::string& what) { throw core::InputError(where + ": " + what); };
  if (!std::isfinite(d_min_m) || !std::isfinite(d_max_m) || !(d_min_m < d_max_m))
    bad("d_min_m < d_max_m (finite) expected");
  if (d_bins < 1 || d_bins > 1000) bad("d_bins in [1, 1000] expected");
  if (modality == Modality::kDistanceTtc) {
    if (!std::isfinite(ttc_min_s) || !std::isfinite(ttc_max_s) || !(ttc_min_s < ttc_max_s))
      bad("ttc_min_s < ttc_max_s (finite) expected");
    if (ttc_bins < 1 || ttc_bins > 1000) bad("ttc_bins in [1, 1000] expected");
  }
  if (!std::isfinite(sigma_factor) || !(sigma_factor > 0.0) || sigma_factor > 100.0)
    bad("sigma_factor in (0, 100] expected");
  if (normalizer_grid_refine < 1 || normalizer_grid_refine > 64)
    bad("normalizer_grid_refine in [1, 64] expected");
}

bool RepresentationParams::operator==(const RepresentationParams& o) const {
  return modality == o.modality && d_min_m == o.d_min_m && d_max_m == o.d_max_m &&
         d_bins == o.d_bins && ttc_min_s == o.ttc_min_s && ttc_max_s == o.ttc_max_s &&
         effective_ttc_bins() == o.effective_ttc_bins() && sigma_factor == o.sigma_factor &&
         kernel_placement == o.kernel_placement && normalization == o.normalization &&
         normalizer_grid_refine == o.normalizer_grid_refine && min_count == o.min_count;
}

std::string to_string(Modality m) { return m == Modality::kDistanceTtc ? "2d" : "1d"; }
std::string to_string(KernelPlacement k) {
  return k == KernelPlacement::kBinCenter ? "bin_center" : "bin_start";
}
std::string to_string(Normalization n) {
  switch (n) {
    case Normalization::kMaxRatio: return "max_ratio";
    case Normalization::kGridMax: return "grid_max";
    case Normalization::kNone: return "none";
  }
  return "?";
}

nlohmann::json to_json(const RepresentationParams& p) {
  return {{"modality", to_string(p.modality)},
          {"d_min_m", p.d_min_m},
          {"d_max_m", p.d_max_m},
          {"d_bins", p.d_bins},
          {"ttc_min_s", p.ttc_min_s},
          {"ttc_max_s", p.ttc_max_s},
          {"ttc_bins", p.effective_ttc_bins()},
          {"sigma_factor", p.sigma_factor},
          {"kernel_placement", to_string(p.kernel_placement)},
          {"normalization", to_string(p.normalization)},
          {"normalizer_grid_refine", p.normalizer_grid_refine},
          {"min_count", p.min_count}};
}

RepresentationParams representation_params_from_json(const nlohmann::json& j,
                                                     const std::string& where,
                                                     const RepresentationParams& base) {
  detail::JsonFields f(j, where);
  RepresentationParams p = base;
  std::string s;
  if (f.has("modality")) {
    f.get("modality", s);
    if (s == "2d") p.modality = Modality::kDistanceTtc;
    else if (s == "1d") p.modality = Modality::kDistanceOnly;
    else f.fail("modality", "\"2d\" or \"1d\"", j.at("modality"));
  }
  f.get("d_min_m", p.d_min_m);
  f.get("d_max_m", p.d_max_m);
  f.get("d_bins", p.d_bins);
  f.get("ttc_min_s", p.ttc_min_s);
  f.get("ttc_max_s", p.ttc_max_s);
  f.get("ttc_bins", p.ttc_bins);
  f.get("sigma_factor", p.sigma_factor);
  if (f.has("kernel_placement")) {
    f.get("kernel_placement", s);
    if (s == "bin_center") p.kernel_placement = KernelPlacement::kBinCenter;
    else if (s == "bin_start") p.kernel_placement = KernelPlacement::kBinStart;
    else f.fail("kernel_placement", "\"bin_center\" or \"bin_start\"", j.at("kernel_placement"));
  }
  if (f.has("normalization")) {
    f.get("normalization", s);
    if (s == "max_ratio") p.normalization = Normalization::kMaxRatio;
    else if (s == "grid_max") p.normalization = Normalization::kGridMax;
    else if (s == "none") p.normalization = Normalization::kNone;
    else f.fail("normalization", "\"max_ratio\", \"grid_max\" or \"none\"", j.at("normalization"));
  }
  f.get("normalizer_grid_refine", p.normalizer_grid_refine);
  f.get("min_count", p.min_count);
  f.finish();
  if (p.modality == Modality::kDistanceOnly) p.ttc_bins = 1;
  p.validate(where);
  return p;
}

}  // namespace periskin::pps
