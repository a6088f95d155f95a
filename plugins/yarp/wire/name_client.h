// NameClient: the client side of the name-server text protocol over TCP (one connection
// per command, as YARP does), for a standard `yarpserver` or our NameServer.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "plugins/yarp/wire/contact.h"

namespace periskin::yarp {

class NameClient {
 public:
  explicit NameClient(std::string host = "127.0.0.1", int port = 10000, int timeout_ms = 3000)
      : host_(std::move(host)), port_(port), timeout_ms_(timeout_ms) {}

  const std::string& host() const { return host_; }
  int port() const { return port_; }

  /// Where a port is registered; nullopt when it is unknown.
  std::optional<Contact> query(const std::string& port_name) const;
  /// Registers a port (carrier/host "..." and tcp_port -1: the server chooses) and returns
  /// the registration. Throws core::Error when the server does not confirm it.
  Contact register_port(const std::string& port_name, const std::string& carrier = "tcp",
                        const std::string& host = "...", int tcp_port = -1) const;
  void unregister(const std::string& port_name) const;
  /// Sends any command ("list", "set /p prop v") and returns the reply lines.
  std::vector<std::string> command(const std::string& text) const;

 private:
  std::string host_;
  int port_;
  int timeout_ms_;
};

}  // namespace periskin::yarp
