// Systematic-offset analysis of learned landscapes (paper Fig 8): a weighted orthogonal
// (total) least-squares line through the landscape points (TTC, D), weights = the learned
// representation there, and the D at which the line crosses TTC = 0.
//
// Parameters (RegressionParams), defaults marked *:
//   source        *kBinEstimates: points at the bin centres (the paper's "pairs
//                 [D_i, TTC_i]"); kSmoothedField: a grid of field_grid_refine nodes per
//                 bin, weight = activation (Parzen field)
//   weight        kEstimate: w = f, the eq. 3 estimate (the paper's text);
//                 *kPositiveCount: w = f x (pos + neg) = pos, the estimate weighted by its
//                 evidence (kBinEstimates only). Why not the paper's f: along the band that
//                 the trajectories fill, f is nearly flat (about the positive rate), so
//                 f-weights fit the *shape* of the occupied bins, which the 8 x 4 grid and
//                 its range clip; measured on the Monte Carlo (seeds 1-3; clean / Fig 3
//                 with the -0.10 m offset), f-weights cross at +0.021 / -0.046 m (raw
//                 axes) or -0.13 / -0.30 m (bin-width axes), evidence weights at
//                 +0.002 / -0.091 m (README, "Offset analysis").
//   scaling       *kNone: raw [D, TTC] coordinates in m and s, as the paper writes it;
//                 kBinWidth: both axes divided by their bin width first
//   weight_exponent  weights are w^exponent (1 = the paper)
//   min_count     bins with fewer samples weigh 0; 0 = the model's min_count (the
//                 original figures used 50 for the Monte Carlo, 10-60 on the robot)
// Outputs (SI): offset_m (D at TTC = 0), slope_m_per_s (dD/dTTC), width_m (weighted RMS of
// the D residuals about the line: the landscape's breadth across the ridge),
// total_weight; valid = false when there is no weight or the line is parallel to the D
// axis. Per part: mean and sample sd (n - 1) of the valid taxels' offsets.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "plugins/pps/pps_model.h"

namespace periskin::pps {

struct RegressionParams {
  enum class Source { kBinEstimates, kSmoothedField };
  enum class Scaling { kBinWidth, kNone };
  enum class Weight { kEstimate, kPositiveCount };
  Source source = Source::kBinEstimates;
  Weight weight = Weight::kPositiveCount;
  Scaling scaling = Scaling::kNone;
  int field_grid_refine = 4;
  double weight_exponent = 1.0;
  uint64_t min_count = 0;
};

struct TaxelOffset {
  std::string part;
  int taxel_id = -1;
  bool valid = false;
  double offset_m = 0.0;
  double slope_m_per_s = 0.0;
  double width_m = 0.0;
  double total_weight = 0.0;
};

struct PartOffsets {
  std::string part;
  int taxels = 0;
  double mean_m = 0.0;
  double sd_m = 0.0;
};

/// Weighted orthogonal regression on arbitrary points (x = TTC, y = D), already scaled.
/// Returns {valid, intercept at x = 0, slope dy/dx, weighted RMS of y residuals}.
struct LineFit {
  bool valid = false;
  double intercept = 0.0;
  double slope = 0.0;
  double rms_residual = 0.0;
  double total_weight = 0.0;
};
LineFit weighted_orthogonal_fit(const std::vector<double>& x, const std::vector<double>& y,
                                const std::vector<double>& w);

/// Fit on one taxel of a model (2D models only; 1D gives valid = false).
TaxelOffset taxel_offset(const PpsModel& model, int part_index, int taxel_index,
                         const RegressionParams& rp = {});
std::vector<TaxelOffset> model_offsets(const PpsModel& model, const RegressionParams& rp = {});
/// Mean and sd per part, in the order parts first appear.
std::vector<PartOffsets> part_offsets(const std::vector<TaxelOffset>& taxels);
PartOffsets summarize_offsets(const std::string& part, const std::vector<double>& offsets_m);

/// JSON-ready: {"taxels": {"<part>/<id>": {"regression_offset_m", ...}}, "parts": {...}}.
nlohmann::json offsets_to_json(const std::vector<TaxelOffset>& taxels,
                               const std::vector<PartOffsets>& parts);

}  // namespace periskin::pps
