// Contact: where a named port can be reached (name, host, TCP port, carrier), as the
// name server records it.
#pragma once

#include <string>

namespace periskin::yarp {

struct Contact {
  std::string name;
  std::string host = "127.0.0.1";
  int port = 0;
  std::string carrier = "tcp";

  bool valid() const { return port > 0 && !host.empty(); }
  bool operator==(const Contact& o) const {
    return name == o.name && host == o.host && port == o.port && carrier == o.carrier;
  }
};

}  // namespace periskin::yarp
