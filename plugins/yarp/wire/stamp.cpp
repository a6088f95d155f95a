// Stamp envelope text (stamp.h).
#include "plugins/yarp/wire/stamp.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace periskin::yarp {

std::string format_stamp(const Stamp& s) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%d %.15g", static_cast<int>(s.count), s.time);
  return buf;
}

std::optional<Stamp> parse_stamp(std::string_view text) {
  const std::string s(text);
  const char* p = s.c_str();
  char* end = nullptr;
  errno = 0;
  const long count = std::strtol(p, &end, 10);
  if (end == p || errno == ERANGE || count < std::numeric_limits<std::int32_t>::min() ||
      count > std::numeric_limits<std::int32_t>::max()) {
    return std::nullopt;
  }
  p = end;
  const double time = std::strtod(p, &end);
  if (end == p) return std::nullopt;
  return Stamp{static_cast<std::int32_t>(count), time};
}

}  // namespace periskin::yarp
