// Positive/negative example counts of one representative taxel over (D, TTC) bins, and
// the frequentist estimate of paper eq. 3.
//
// Layout: counts are stored D-major, index = d_bin * ttc_bins + ttc_bin (the order of the
// original .ini files and of the Matlab posH/negH). In the distance-only modality there is
// one TTC bin and TTC is ignored.
// Binning: bin = floor((x - min) / width) for x in [min, max]; x == max falls in the last
// bin (the original wrote one past the end there); x outside the range, or NaN, is not
// binned. (The original 2D C++ also used the D origin for the TTC index: fixed here.)
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "plugins/pps/representation_params.h"

namespace periskin::pps {

/// Bin of x in [lo, hi] split into n equal bins; nullopt outside or NaN.
std::optional<int> bin_index(double x, double lo, double hi, int n);

class TaxelHistogram {
 public:
  TaxelHistogram() = default;
  explicit TaxelHistogram(const RepresentationParams& params);

  int d_bins() const { return d_bins_; }
  int ttc_bins() const { return ttc_bins_; }
  int size() const { return static_cast<int>(positive_.size()); }

  /// Flat bin index of (d, ttc) or nullopt when outside the ranges.
  std::optional<int> bin_of(double d, double ttc, const RepresentationParams& params) const;

  /// Count one sample; returns false (and counts nothing) when outside the ranges.
  bool add_positive(double d, double ttc, const RepresentationParams& params);
  bool add_negative(double d, double ttc, const RepresentationParams& params);

  uint64_t positive(int bin) const { return positive_[bin]; }
  uint64_t negative(int bin) const { return negative_[bin]; }
  uint64_t positive(int d_bin, int ttc_bin) const { return positive_[d_bin * ttc_bins_ + ttc_bin]; }
  uint64_t negative(int d_bin, int ttc_bin) const { return negative_[d_bin * ttc_bins_ + ttc_bin]; }
  const std::vector<uint64_t>& positives() const { return positive_; }
  const std::vector<uint64_t>& negatives() const { return negative_; }
  void set_counts(std::vector<uint64_t> positive, std::vector<uint64_t> negative);
  void add_counts(int bin, uint64_t positive, uint64_t negative);

  /// Eq. 3: pos / (pos + neg); 0 when pos + neg < max(min_count, 1).
  double estimate(int bin, uint64_t min_count = 1) const;
  uint64_t total_positive() const;
  uint64_t total_negative() const;
  void clear();
  /// Incremented on every change; caches compare it to know when to rebuild.
  uint64_t revision() const { return revision_; }

 private:
  int d_bins_ = 0;
  int ttc_bins_ = 0;
  std::vector<uint64_t> positive_;
  std::vector<uint64_t> negative_;
  uint64_t revision_ = 0;
};

}  // namespace periskin::pps
