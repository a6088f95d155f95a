#include "plugins/yarp/adapter/port_names.h"

namespace periskin::yarp {

bool valid_port_name(const std::string& name) {
  if (name.size() < 2 || name.size() > 200 || name[0] != '/') return false;
  for (char c : name) {
    if (c <= ' ' || c > '~' || c == '"' || c == '(' || c == ')' || c == '[' || c == ']') return false;
  }
  return name.find("//") == std::string::npos;
}

bool valid_port_prefix(const std::string& prefix) {
  return valid_port_name(prefix) && prefix.back() != '/';
}

}  // namespace periskin::yarp
