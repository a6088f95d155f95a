// The stamp every bus message carries: when (sim step and time) and in which global order
// it was published. Stamps come from the simulation clock only, never from wall time.
#pragma once

#include <cstdint>

namespace periskin::bus {

struct Stamp {
  int64_t step = 0;   ///< physics step index k during which the message was published
  double t = 0.0;     ///< simulation time of the publishing phase, s
  uint64_t seq = 0;   ///< global publication order on this bus (1, 2, ...)
};

}  // namespace periskin::bus
