// When a plugin with a rate runs, on the simulation clock.
//
// With time step dt and rate r (Hz, r <= 1/dt), the plugin runs at step k when
// floor(k * dt * r) > floor((k - 1) * dt * r), and always at k = 0: on average exactly r
// times per simulated second, with no drift (e.g. 30 Hz at 1 kHz runs at steps 0, 34, 67,
// 100, ...). A rate of 0 means every step.
#pragma once

#include <cstdint>

namespace periskin::runner {

class RateSchedule {
 public:
  RateSchedule(double rate_hz, double time_step);
  bool due(int64_t step) const;
  double rate_hz() const { return rate_hz_; }

 private:
  double rate_hz_;
  double time_step_;
  bool every_step_;
};

}  // namespace periskin::runner
