// Stamp: the (count, time) envelope YARP attaches to a message (yarp::os::Stamp), and
// its text form "<seq> <time>" as carried in a PortCommand ("D 0 1797060668.45712").
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace periskin::yarp {

struct Stamp {
  std::int32_t count = 0;
  double time = 0.0;  ///< seconds (YARP uses the wall clock, epoch based)

  bool operator==(const Stamp& o) const { return count == o.count && time == o.time; }
};

/// "<count> <time>", time printed with 15 significant digits as YARP does (%.15g).
std::string format_stamp(const Stamp& s);
/// Parses "<count> <time>" (what follows "D "); nullopt when it does not hold both.
std::optional<Stamp> parse_stamp(std::string_view text);

}  // namespace periskin::yarp
