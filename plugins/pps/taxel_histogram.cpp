#include "plugins/pps/taxel_histogram.h"

#include <cmath>
#include <numeric>
#include <stdexcept>

namespace periskin::pps {

std::optional<int> bin_index(double x, double lo, double hi, int n) {
  if (!(x >= lo && x <= hi)) return std::nullopt;  // also rejects NaN
  int b = static_cast<int>(std::floor((x - lo) / (hi - lo) * n));
  if (b >= n) b = n - 1;
  if (b < 0) b = 0;
  return b;
}

TaxelHistogram::TaxelHistogram(const RepresentationParams& params)
    : d_bins_(params.d_bins),
      ttc_bins_(params.effective_ttc_bins()),
      positive_(params.num_bins(), 0),
      negative_(params.num_bins(), 0) {}

std::optional<int> TaxelHistogram::bin_of(double d, double ttc,
                                          const RepresentationParams& params) const {
  const auto bd = bin_index(d, params.d_min_m, params.d_max_m, d_bins_);
  if (!bd) return std::nullopt;
  if (params.modality == Modality::kDistanceOnly) return *bd;
  const auto bt = bin_index(ttc, params.ttc_min_s, params.ttc_max_s, ttc_bins_);
  if (!bt) return std::nullopt;
  return *bd * ttc_bins_ + *bt;
}

bool TaxelHistogram::add_positive(double d, double ttc, const RepresentationParams& params) {
  const auto b = bin_of(d, ttc, params);
  if (!b) return false;
  ++positive_[*b];
  ++revision_;
  return true;
}

bool TaxelHistogram::add_negative(double d, double ttc, const RepresentationParams& params) {
  const auto b = bin_of(d, ttc, params);
  if (!b) return false;
  ++negative_[*b];
  ++revision_;
  return true;
}

void TaxelHistogram::set_counts(std::vector<uint64_t> positive, std::vector<uint64_t> negative) {
  if (positive.size() != positive_.size() || negative.size() != negative_.size())
    throw std::invalid_argument("TaxelHistogram::set_counts: size mismatch");
  positive_ = std::move(positive);
  negative_ = std::move(negative);
  ++revision_;
}

void TaxelHistogram::add_counts(int bin, uint64_t positive, uint64_t negative) {
  positive_.at(bin) += positive;
  negative_.at(bin) += negative;
  ++revision_;
}

double TaxelHistogram::estimate(int bin, uint64_t min_count) const {
  const uint64_t p = positive_[bin];
  const uint64_t n = p + negative_[bin];
  if (n == 0 || n < min_count) return 0.0;
  return static_cast<double>(p) / static_cast<double>(n);
}

uint64_t TaxelHistogram::total_positive() const {
  return std::accumulate(positive_.begin(), positive_.end(), uint64_t{0});
}
uint64_t TaxelHistogram::total_negative() const {
  return std::accumulate(negative_.begin(), negative_.end(), uint64_t{0});
}

void TaxelHistogram::clear() {
  std::fill(positive_.begin(), positive_.end(), 0);
  std::fill(negative_.begin(), negative_.end(), 0);
  ++revision_;
}

}  // namespace periskin::pps
