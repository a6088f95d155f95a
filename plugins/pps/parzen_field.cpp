#include "plugins/pps/parzen_field.h"

#include <algorithm>
#include <cmath>

namespace periskin::pps {
namespace {

std::vector<double> centers(double lo, double bw, int n, KernelPlacement k) {
  std::vector<double> c(n);
  const double off = k == KernelPlacement::kBinCenter ? 0.5 : 0.0;
  for (int i = 0; i < n; ++i) c[i] = lo + (i + off) * bw;
  return c;
}

inline double gauss(double x, double c, double s) {
  const double u = (x - c) / s;
  return std::exp(-0.5 * u * u);
}

bool in_range(const RepresentationParams& p, double d, double ttc) {
  if (!(d >= p.d_min_m && d <= p.d_max_m)) return false;
  if (p.modality == Modality::kDistanceOnly) return true;
  return ttc >= p.ttc_min_s && ttc <= p.ttc_max_s;
}

double max_estimate(const TaxelHistogram& h, const RepresentationParams& p) {
  double m = 0.0;
  for (int b = 0; b < h.size(); ++b) m = std::max(m, h.estimate(b, p.min_count));
  return m;
}

double scale_from(double max_r, double grid_max, Normalization n) {
  if (!(grid_max > 0.0)) return 0.0;
  switch (n) {
    case Normalization::kMaxRatio: return max_r / grid_max;
    case Normalization::kGridMax: return 1.0 / grid_max;
    case Normalization::kNone: return 1.0;
  }
  return 0.0;
}

}  // namespace

std::vector<double> kernel_centers_d(const RepresentationParams& p) {
  return centers(p.d_min_m, p.d_bin_width(), p.d_bins, p.kernel_placement);
}
std::vector<double> kernel_centers_ttc(const RepresentationParams& p) {
  if (p.modality == Modality::kDistanceOnly) return {0.0};
  return centers(p.ttc_min_s, p.ttc_bin_width(), p.ttc_bins, p.kernel_placement);
}

double parzen_sum_direct(const TaxelHistogram& h, const RepresentationParams& p, double d,
                         double ttc) {
  const double off = p.kernel_placement == KernelPlacement::kBinCenter ? 0.5 : 0.0;
  const double bwd = p.d_bin_width();
  const double sd = p.sigma_factor * bwd;
  const bool two_d = p.modality == Modality::kDistanceTtc;
  const double bwt = two_d ? p.ttc_bin_width() : 1.0;
  const double st = two_d ? p.sigma_factor * bwt : 1.0;
  double s = 0.0;
  for (int i = 0; i < h.d_bins(); ++i) {
    for (int j = 0; j < h.ttc_bins(); ++j) {
      const double r = h.estimate(i * h.ttc_bins() + j, p.min_count);
      if (r == 0.0) continue;
      s += r * gauss(d, p.d_min_m + (i + off) * bwd, sd) *
           (two_d ? gauss(ttc, p.ttc_min_s + (j + off) * bwt, st) : 1.0);
    }
  }
  return s;
}

double parzen_scale_direct(const TaxelHistogram& h, const RepresentationParams& p) {
  const int R = p.normalizer_grid_refine;
  const int nk = R * p.d_bins;
  const int nl = p.modality == Modality::kDistanceTtc ? R * p.ttc_bins : 0;
  double m = 0.0;
  for (int k = 0; k <= nk; ++k) {
    const double d = p.d_min_m + k * p.d_bin_width() / R;
    for (int l = 0; l <= nl; ++l) {
      const double t = nl == 0 ? 0.0 : p.ttc_min_s + l * p.ttc_bin_width() / R;
      m = std::max(m, parzen_sum_direct(h, p, d, t));
    }
  }
  return scale_from(max_estimate(h, p), m, p.normalization);
}

double activation_direct(const TaxelHistogram& h, const RepresentationParams& p, double d,
                         double ttc) {
  if (!in_range(p, d, ttc)) return 0.0;
  const double c = parzen_scale_direct(h, p);
  if (c == 0.0) return 0.0;
  return std::clamp(c * parzen_sum_direct(h, p, d, ttc), 0.0, 1.0);
}

// --- SmoothingTables ---------------------------------------------------------------------

SmoothingTables::SmoothingTables(const RepresentationParams& p, int nodes_per_sigma)
    : params_(p), nd_(p.d_bins), nt_(p.effective_ttc_bins()) {
  const bool two_d = p.modality == Modality::kDistanceTtc;
  nodes_per_sigma = std::max(nodes_per_sigma, 4);
  nodes_d_ = static_cast<int>(std::ceil(p.d_bins * nodes_per_sigma / p.sigma_factor)) + 1;
  nodes_t_ = two_d ? static_cast<int>(std::ceil(p.ttc_bins * nodes_per_sigma / p.sigma_factor)) + 1 : 2;
  // Bound the tables (~32 MB at most) for extreme bin counts or tiny sigmas.
  constexpr int kMaxEntries = 1 << 22;
  nodes_d_ = std::max(2, std::min(nodes_d_, kMaxEntries / nd_));
  nodes_t_ = std::max(2, std::min(nodes_t_, kMaxEntries / nt_));
  const auto cd = kernel_centers_d(p);
  const auto ct = kernel_centers_ttc(p);
  const double sd = p.sigma_factor * p.d_bin_width();
  const double st = two_d ? p.sigma_factor * p.ttc_bin_width() : 1.0;
  const double hd = (p.d_max_m - p.d_min_m) / (nodes_d_ - 1);
  const double ht = two_d ? (p.ttc_max_s - p.ttc_min_s) / (nodes_t_ - 1) : 1.0;
  inv_hd_ = 1.0 / hd;
  inv_ht_ = two_d ? 1.0 / ht : 0.0;
  table_d_.resize(static_cast<size_t>(nodes_d_) * nd_);
  table_t_.resize(static_cast<size_t>(nodes_t_) * nt_);
  for (int n = 0; n < nodes_d_; ++n) {
    const double d = p.d_min_m + n * hd;
    for (int i = 0; i < nd_; ++i) table_d_[n * nd_ + i] = gauss(d, cd[i], sd);
  }
  for (int n = 0; n < nodes_t_; ++n) {
    const double t = p.ttc_min_s + n * ht;
    for (int j = 0; j < nt_; ++j) table_t_[n * nt_ + j] = two_d ? gauss(t, ct[j], st) : 1.0;
  }
  const int R = p.normalizer_grid_refine;
  gnd_ = R * p.d_bins + 1;
  gnt_ = two_d ? R * p.ttc_bins + 1 : 1;
  grid_d_.resize(static_cast<size_t>(gnd_) * nd_);
  grid_t_.resize(static_cast<size_t>(gnt_) * nt_);
  for (int k = 0; k < gnd_; ++k) {
    const double d = p.d_min_m + k * p.d_bin_width() / R;
    for (int i = 0; i < nd_; ++i) grid_d_[k * nd_ + i] = gauss(d, cd[i], sd);
  }
  for (int l = 0; l < gnt_; ++l) {
    const double t = two_d ? p.ttc_min_s + l * p.ttc_bin_width() / R : 0.0;
    for (int j = 0; j < nt_; ++j) grid_t_[l * nt_ + j] = two_d ? gauss(t, ct[j], st) : 1.0;
  }
}

// --- ParzenCache ---------------------------------------------------------------------------

void ParzenCache::update(const TaxelHistogram& h, const SmoothingTables& t) {
  if (fresh(h)) return;
  const auto& p = t.params();
  const int nd = t.d_kernels(), nt = t.ttc_kernels();
  std::vector<double> r(static_cast<size_t>(nd) * nt, 0.0);
  double max_r = 0.0;
  for (int b = 0; b < nd * nt; ++b) {
    r[b] = h.estimate(b, p.min_count);
    max_r = std::max(max_r, r[b]);
  }
  // Field maximum over the normaliser grid: G_d R G_t^T, via the row products.
  std::vector<double> row(nt);
  double m = 0.0;
  if (max_r > 0.0) {
    for (int k = 0; k < t.grid_d_nodes(); ++k) {
      const double* gd = &t.grid_d()[static_cast<size_t>(k) * nd];
      std::fill(row.begin(), row.end(), 0.0);
      for (int i = 0; i < nd; ++i)
        for (int j = 0; j < nt; ++j) row[j] += gd[i] * r[i * nt + j];
      for (int l = 0; l < t.grid_ttc_nodes(); ++l) {
        const double* gt = &t.grid_ttc()[static_cast<size_t>(l) * nt];
        double s = 0.0;
        for (int j = 0; j < nt; ++j) s += row[j] * gt[j];
        m = std::max(m, s);
      }
    }
  }
  scale_ = scale_from(max_r, m, p.normalization);
  weights_.resize(r.size());
  for (size_t b = 0; b < r.size(); ++b) weights_[b] = static_cast<float>(r[b] * scale_);
  all_zero_ = scale_ == 0.0;
  built_ = true;
  revision_ = h.revision();
}

double ParzenCache::activation_general(double d, double ttc, const SmoothingTables& t) const {
  const int nd = t.d_kernels(), nt = t.ttc_kernels();
  std::vector<float> vd(nd), vt(nt);
  t.kernels_d(d, vd.data());
  t.kernels_ttc(ttc, vt.data());
  double s = 0.0;
  for (int i = 0; i < nd; ++i) {
    double r = 0.0;
    const float* w = &weights_[static_cast<size_t>(i) * nt];
    for (int j = 0; j < nt; ++j) r += w[j] * vt[j];
    s += vd[i] * r;
  }
  return std::clamp(s, 0.0, 1.0);
}

}  // namespace periskin::pps
