// Parzen-window smoothing of the eq. 3 estimates (paper eqs. 4-5) and the activation of a
// taxel at the exact (D, TTC) of a stimulus.
//
// The documented formula (what activation_direct() evaluates with std::exp):
//   r_ij  = eq. 3 estimate of bin (i, j) (0 below min_count)
//   K_i(D) = exp(-(D - cD_i)^2 / (2 sD^2)),  L_j(T) = exp(-(T - cT_j)^2 / (2 sT^2))
//   S(D, T) = sum_ij r_ij K_i(D) L_j(T)              (1D: L_j == 1, one TTC bin)
//   cD_i = d_min + (i + 1/2) bwD (kBinCenter) or d_min + i bwD (kBinStart); likewise cT_j
//   sD = sigma_factor bwD, sT = sigma_factor bwT
//   M = max of S over the grid nodes d_min + k bwD / R, ttc_min + l bwT / R,
//       k = 0..R dbins, l = 0..R ttcbins, R = normalizer_grid_refine
//   a(D, T) = clip(c S(D, T), 0, 1) with c = max_ij r_ij / M (kMaxRatio), 1 / M (kGridMax)
//            or 1 (kNone); a = 0 when M = 0, and a = 0 (silent) when D is outside
//            [d_min, d_max] or, in 2D, TTC outside [ttc_min, ttc_max] (receding or static
//            stimuli have TTC < 0 or +inf).
// (The Gaussian's 1/sqrt(2 pi sigma) and eq. 4's 1/n cancel in the normalisation.)
//
// The fast path: S is separable, S = K(D)^T R L(T). SmoothingTables holds K and L sampled
// on fine 1D grids (shared by every taxel with the same parameters); ParzenCache holds one
// taxel's R scaled by c, rebuilt only when the histogram's revision changes. A query is
// two table lookups with linear interpolation and a dbins x ttcbins product, in float
// (half the memory traffic of double; the cache agrees with activation_direct to ~1e-5).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "plugins/pps/representation_params.h"
#include "plugins/pps/taxel_histogram.h"

namespace periskin::pps {

std::vector<double> kernel_centers_d(const RepresentationParams& p);
std::vector<double> kernel_centers_ttc(const RepresentationParams& p);

/// S(D, T) of the formula above, evaluated directly (no range check).
double parzen_sum_direct(const TaxelHistogram& h, const RepresentationParams& p, double d,
                         double ttc);
/// The factor c of the formula above, evaluated directly over the normaliser grid.
double parzen_scale_direct(const TaxelHistogram& h, const RepresentationParams& p);
/// a(D, T), evaluated directly: the reference for the cache, and the original software's
/// recompute-on-every-query cost (the benchmark baseline).
double activation_direct(const TaxelHistogram& h, const RepresentationParams& p, double d,
                         double ttc);

/// Kernel values on fine grids, shared by all taxels of one parameter set.
class SmoothingTables {
 public:
  /// Tables hold nodes_per_sigma nodes per kernel sigma (interpolation error ~ 1e-5 of the
  /// peak at the default 128).
  explicit SmoothingTables(const RepresentationParams& p, int nodes_per_sigma = 128);
  const RepresentationParams& params() const { return params_; }
  int d_kernels() const { return nd_; }
  int ttc_kernels() const { return nt_; }
  /// Interpolated kernel values at d (out: d_kernels values); d must be in range.
  void kernels_d(double d, float* out) const {
    lerp_row(table_d_.data(), nodes_d_, nd_, (d - params_.d_min_m) * inv_hd_, out);
  }
  void kernels_ttc(double ttc, float* out) const {
    if (nt_ == 1 && params_.modality == Modality::kDistanceOnly) {
      out[0] = 1.0f;
      return;
    }
    lerp_row(table_t_.data(), nodes_t_, nt_, (ttc - params_.ttc_min_s) * inv_ht_, out);
  }
  /// True if (d, ttc) is inside the ranges (TTC ignored in 1D).
  bool in_range(double d, double ttc) const {
    if (!(d >= params_.d_min_m && d <= params_.d_max_m)) return false;
    return params_.modality == Modality::kDistanceOnly ||
           (ttc >= params_.ttc_min_s && ttc <= params_.ttc_max_s);
  }
  /// Kernel values at the normaliser grid nodes: rows = nodes, cols = kernels.
  const std::vector<double>& grid_d() const { return grid_d_; }
  const std::vector<double>& grid_ttc() const { return grid_t_; }
  int grid_d_nodes() const { return gnd_; }
  int grid_ttc_nodes() const { return gnt_; }

 private:
  static void lerp_row(const float* table, int nodes, int width, double u, float* out) {
    int n = static_cast<int>(u);
    if (n < 0) n = 0;
    if (n > nodes - 2) n = nodes - 2;
    const float f = static_cast<float>(u - n);
    const float* a = table + static_cast<size_t>(n) * width;
    const float* b = a + width;
    for (int k = 0; k < width; ++k) out[k] = a[k] + f * (b[k] - a[k]);
  }
  RepresentationParams params_;
  int nd_, nt_, nodes_d_, nodes_t_;
  double inv_hd_, inv_ht_;
  std::vector<float> table_d_, table_t_;  // nodes x nd_, nodes x nt_ (float: half the
                                          // memory traffic; error ~1e-7)
  std::vector<double> grid_d_, grid_t_;
  int gnd_, gnt_;
};

/// One taxel's smoothed field, cached.
class ParzenCache {
 public:
  /// Rebuilds if `h` changed since the last build (or never built).
  void update(const TaxelHistogram& h, const SmoothingTables& t);
  bool fresh(const TaxelHistogram& h) const { return built_ && revision_ == h.revision(); }
  /// a(D, T) from the cache; update() must have been called for the current histogram.
  double activation(double d, double ttc, const SmoothingTables& t) const {
    if (all_zero_ || !t.in_range(d, ttc)) return 0.0;
    if (t.ttc_kernels() == 4 && t.d_kernels() <= 64) return activation_4(d, ttc, t);
    return activation_general(d, ttc, t);
  }
  /// The factor c (see formula) of the last build.
  double scale() const { return scale_; }

 private:
  // The paper's 4 TTC bins: a fixed-width inner loop (vectorises).
  double activation_4(double d, double ttc, const SmoothingTables& t) const {
    alignas(32) float kd[64];
    alignas(32) float kt[4];
    t.kernels_d(d, kd);
    t.kernels_ttc(ttc, kt);
    const float* w = weights_.data();
    float s = 0.0f;
    for (int i = 0, nd = t.d_kernels(); i < nd; ++i, w += 4)
      s += kd[i] * (w[0] * kt[0] + w[1] * kt[1] + w[2] * kt[2] + w[3] * kt[3]);
    return s < 0.0f ? 0.0 : (s > 1.0f ? 1.0 : static_cast<double>(s));
  }
  double activation_general(double d, double ttc, const SmoothingTables& t) const;
  std::vector<float> weights_;  // c r_ij, D-major
  double scale_ = 0.0;
  bool all_zero_ = true;
  bool built_ = false;
  uint64_t revision_ = 0;
};

}  // namespace periskin::pps
