// Checks of the YARP port names and prefixes the adapter is configured with.
#pragma once

#include <string>

namespace periskin::yarp {

/// '/' followed by 1..200 printable characters without spaces, quotes or parentheses.
bool valid_port_name(const std::string& name);
/// A port name that does not end in '/' (ports are named prefix + "/...").
bool valid_port_prefix(const std::string& prefix);

}  // namespace periskin::yarp
