// Parameters of one taxel's peripersonal-space representation (paper "Internal
// representation", eqs. 3-5), with the paper's values as defaults and factories for the
// original software's generations (see README.md, "Parameters").
//
// Fields (SI units):
//   modality              kDistanceTtc (2D: D x TTC, paper) or kDistanceOnly (1D, Fig S2)
//   d_min_m, d_max_m      distance range [m]; paper [-0.10, 0.20]
//   d_bins                number of D bins; paper 8 (original 1D: 20)
//   ttc_min_s, ttc_max_s  time-to-contact range [s]; paper [0, 3] (robot code: [0, 1.2])
//   ttc_bins              number of TTC bins; paper 4 (ignored, = 1, in 1D)
//   sigma_factor          Parzen sigma = sigma_factor x bin width per dimension;
//                         paper 1.0, 2014 code and Matlab figures 0.75
//   kernel_placement      kernels at bin centres (paper reading) or bin starts (original)
//   normalization         how the smoothed sum is mapped into [0, 1] (see Normalization)
//   normalizer_grid_refine nodes per bin width of the grid over which the field maximum
//                         is taken (nodes lo + k bw / refine, k = 0 .. refine x bins)
//   min_count             a bin with fewer than min_count samples has estimate 0
//                         (C++ smoothing: 1; skinGui display: 5; Matlab figures 10-60)
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

namespace periskin::pps {

enum class Modality { kDistanceTtc, kDistanceOnly };
enum class KernelPlacement { kBinCenter, kBinStart };

/// kMaxRatio: field scaled so that its grid maximum equals the largest bin estimate
///            (Matlab figures; activation keeps the probability scale). Paper default.
/// kGridMax:  field divided by its grid maximum, so the peak is 1 (original C++).
/// kNone:     the raw kernel-weighted sum (unit-height kernels), clipped to [0, 1].
enum class Normalization { kMaxRatio, kGridMax, kNone };

struct RepresentationParams {
  Modality modality = Modality::kDistanceTtc;
  double d_min_m = -0.10;
  double d_max_m = 0.20;
  int d_bins = 8;
  double ttc_min_s = 0.0;
  double ttc_max_s = 3.0;
  int ttc_bins = 4;
  double sigma_factor = 1.0;
  KernelPlacement kernel_placement = KernelPlacement::kBinCenter;
  Normalization normalization = Normalization::kMaxRatio;
  int normalizer_grid_refine = 4;
  uint64_t min_count = 1;

  /// The paper's text: 2D, 8 x 4, D [-0.1, 0.2] m, TTC [0, 3] s, sigma = bin width.
  static RepresentationParams paper();
  /// The 2014-15 C++ on the robot: TTC [0, 1.2] s, sigma 0.75 bw, kernels at bin starts,
  /// normalised by the grid maximum.
  static RepresentationParams original_2014();
  /// The 2016+ C++ 2D model: as 2014 but sigma = bin width.
  static RepresentationParams original_head_2d();
  /// Distance-only model (Fig S2; C++ HEAD 1D default): 20 bins over [-0.1, 0.2] m.
  static RepresentationParams distance_only();

  int effective_ttc_bins() const { return modality == Modality::kDistanceOnly ? 1 : ttc_bins; }
  int num_bins() const { return d_bins * effective_ttc_bins(); }
  double d_bin_width() const { return (d_max_m - d_min_m) / d_bins; }
  double ttc_bin_width() const { return (ttc_max_s - ttc_min_s) / ttc_bins; }

  /// Throws core::InputError("<where>: ...") if a value is out of its domain.
  void validate(const std::string& where = "pps params") const;
  bool operator==(const RepresentationParams& o) const;
  bool operator!=(const RepresentationParams& o) const { return !(*this == o); }
};

std::string to_string(Modality m);
std::string to_string(KernelPlacement k);
std::string to_string(Normalization n);

nlohmann::json to_json(const RepresentationParams& p);
/// Strict: unknown keys, wrong types or invalid values throw core::InputError naming
/// `where` and the key. Keys absent from `j` keep their value from `base`.
RepresentationParams representation_params_from_json(const nlohmann::json& j,
                                                     const std::string& where,
                                                     const RepresentationParams& base = {});

}  // namespace periskin::pps
