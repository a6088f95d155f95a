// PortOptions: the configuration every port type shares.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "plugins/yarp/wire/contact.h"
#include "plugins/yarp/wire/limits.h"
#include "plugins/yarp/wire/wire_version.h"

namespace periskin::yarp {

struct NameServerAddress {
  std::string host = "127.0.0.1";
  int port = 10000;
};

struct PortOptions {
  /// Where the port listens. Loopback unless configured otherwise.
  std::string host = "127.0.0.1";
  int port = 0;  ///< 0: an ephemeral port
  /// The IP registered with the name server (empty: host, or 127.0.0.1 for 0.0.0.0).
  std::string advertise_host;
  /// Register with this name server on open(), unregister on close(); nullopt: don't.
  std::optional<NameServerAddress> name_server;
  WireVersion version = WireVersion::kYarp3;
  DecodeLimits limits;
  std::size_t max_connections = 32;
  /// Limit for a connection's header phase, and for a message once it has started.
  int handshake_timeout_ms = 5000;
  int io_timeout_ms = 5000;
  /// Output: messages waiting per connection; when full the oldest is dropped (1: the
  /// latest sample wins, as YARP's BufferedPort). Input: messages waiting in read().
  std::size_t max_queue = 1;
  std::size_t max_input_queue = 256;
};

}  // namespace periskin::yarp
