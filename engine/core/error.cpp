#include "engine/core/error.h"

namespace periskin::core {

std::string location_prefix(const std::string& file, int line, int column) {
  std::string out = file;
  if (line > 0) {
    out += ":" + std::to_string(line);
    if (column > 0) out += ":" + std::to_string(column);
  }
  return out + ": ";
}

}  // namespace periskin::core
