#include "engine/runner/rate_schedule.h"

#include <cmath>

namespace periskin::runner {

RateSchedule::RateSchedule(double rate_hz, double time_step)
    : rate_hz_(rate_hz > 0.0 ? rate_hz : 1.0 / time_step),
      time_step_(time_step),
      every_step_(rate_hz <= 0.0 || std::abs(rate_hz * time_step - 1.0) < 1e-9) {}

bool RateSchedule::due(int64_t step) const {
  if (every_step_ || step == 0) return true;
  // Ticks counted in long double with a tiny tolerance so that exact multiples (e.g. 50 Hz
  // at 1 kHz) land on the intended step despite decimal time steps.
  const long double a = static_cast<long double>(step) * time_step_ * rate_hz_ + 1e-9L;
  const long double b = static_cast<long double>(step - 1) * time_step_ * rate_hz_ + 1e-9L;
  return std::floor(a) > std::floor(b);
}

}  // namespace periskin::runner
