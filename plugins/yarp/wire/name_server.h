// NameServer: a small name server compatible with `yarpserver`'s text protocol (query,
// register, unregister, list, set/get/check, route, announce), so that tests and users
// without YARP can run everything. It keeps its table in memory. Like yarpserver it is
// also the port /root: commands sent as Bottles over tcp or text carriers get the same
// legacy text replies (and Bottles for `bot query` / `bot list`).
#pragma once

#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "plugins/yarp/wire/bottle.h"
#include "plugins/yarp/wire/carrier.h"
#include "plugins/yarp/wire/contact.h"
#include "plugins/yarp/wire/limits.h"
#include "plugins/yarp/wire/listener.h"

namespace periskin::yarp {

struct NameServerOptions {
  std::string host = "127.0.0.1";  ///< where to listen (and the IP it registers for itself)
  int port = 10000;                ///< 0: an ephemeral port (tests)
  /// Ports the server hands out start at base+2 (base = the server's port, as yarpserver).
  int max_assigned = 9999;
  std::size_t max_connections = 64;
  int timeout_ms = 3000;  ///< per command connection
  DecodeLimits limits;
};

class NameServer {
 public:
  explicit NameServer(NameServerOptions options = {});
  ~NameServer();
  NameServer(const NameServer&) = delete;
  NameServer& operator=(const NameServer&) = delete;

  /// Starts listening. Throws core::Error when the address is taken.
  void start();
  void stop();
  int port() const { return listener_.port(); }
  const std::string& host() const { return options_.host; }

  /// The reply lines (without "\r\n") the server sends for one command; public so that
  /// it can be tested without sockets.
  std::vector<std::string> handle(const std::vector<std::string>& words, const std::string& peer_ip);
  std::optional<Contact> lookup(const std::string& name) const;
  /// The Bottle replies of `bot query PORT` and `bot list` (the only commands yarpserver
  /// answers with a Bottle); nullopt for any other command.
  std::optional<Bottle> handle_bot(const std::vector<std::string>& words) const;

 private:
  void serve(Socket& s);
  /// /root as an ordinary port: commands arrive as Bottles (tcp or text carriers).
  void serve_as_port(Socket& s, SocketSource& src, const ConnectionHeader& h);
  int assign_port_locked();

  NameServerOptions options_;
  Listener listener_;
  mutable std::mutex mutex_;
  std::map<std::string, Contact> ports_;
  std::map<std::string, std::map<std::string, std::vector<std::string>>> properties_;
};

}  // namespace periskin::yarp
