// RpcClient: one persistent connection to a port for request/reply (`~d` then a Bottle;
// the reply is read straight off the stream, then the ack). Also the admin client that
// `yarp connect` / `yarp disconnect` are made of (admin_command, connect_ports).
#pragma once

#include <mutex>
#include <optional>
#include <string>

#include "plugins/yarp/wire/bottle.h"
#include "plugins/yarp/wire/carrier.h"
#include "plugins/yarp/wire/contact.h"
#include "plugins/yarp/wire/limits.h"
#include "plugins/yarp/wire/name_client.h"
#include "plugins/yarp/wire/socket.h"
#include "plugins/yarp/wire/wire_version.h"

namespace periskin::yarp {

struct RpcClientOptions {
  std::string sender = "anon_rpc";  ///< our name in the header (a port name or a tool name)
  Carrier carrier = Carrier::kTcp;  ///< tcp or fast_tcp
  WireVersion version = WireVersion::kYarp3;
  DecodeLimits limits;
  int timeout_ms = 5000;  ///< connect, and wait for each reply
  bool admin = false;     ///< send requests as admin messages (~a) to the port itself
};

class RpcClient {
 public:
  /// Connects now; throws core::Error when the server cannot be reached.
  explicit RpcClient(const Contact& server, RpcClientOptions options = {});
  ~RpcClient();

  /// Sends a request and returns the reply, or nullopt when the server sent only an ack
  /// (a plain reader). Throws WireError / core::Error; the connection is then closed.
  std::optional<Bottle> call(const Bottle& request);
  /// Sends "q" and closes. Idempotent.
  void close();
  bool connected() const { return socket_.valid(); }

 private:
  Contact server_;
  RpcClientOptions options_;
  std::mutex mutex_;
  Socket socket_;
};

/// One admin command to a port (what `yarp admin rpc` does), e.g. [ver] or [list] [out].
Bottle admin_command(const Contact& port, const Bottle& command, int timeout_ms = 5000);
/// `yarp connect SRC DST [carrier]`: asks SRC (found on the name server) to connect to
/// DST. Throws core::Error with the port's message when it refuses.
void connect_ports(const NameClient& names, const std::string& source, const std::string& target,
                   Carrier carrier = Carrier::kTcp);
/// `yarp disconnect SRC DST`. Returns whether SRC had such a connection.
bool disconnect_ports(const NameClient& names, const std::string& source, const std::string& target);

}  // namespace periskin::yarp
