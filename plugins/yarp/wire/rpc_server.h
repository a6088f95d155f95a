// RpcServer: a port that answers every request ('d') with the Bottle its handler returns
// (an empty Bottle when the handler returns nothing, as YARP clients expect a reply), over
// tcp, fast_tcp, text and text_ack (so `yarp rpc` and telnet both work).
#pragma once

#include <functional>

#include "plugins/yarp/wire/port_core.h"

namespace periskin::yarp {

class RpcServer : public PortCore {
 public:
  /// Runs on the connection's thread; several connections may call it concurrently
  /// unless serialize is true (the default).
  using Handler = std::function<Bottle(const Bottle& request)>;

  RpcServer(std::string name, Handler handler, PortOptions options = {}, bool serialize = true);
  ~RpcServer() override;

  std::size_t requests() const { return requests_; }

 protected:
  std::optional<Bottle> on_data(const Bottle& data, const std::optional<Stamp>& stamp,
                                const std::string& sender, bool wants_reply) override;

 private:
  Handler handler_;
  bool serialize_;
  std::mutex mutex_;
  std::atomic<std::size_t> requests_{0};
};

}  // namespace periskin::yarp
