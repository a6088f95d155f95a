// RpcServer (rpc_server.h).
#include "plugins/yarp/wire/rpc_server.h"

#include "engine/core/log.h"

namespace periskin::yarp {

RpcServer::RpcServer(std::string name, Handler handler, PortOptions options, bool serialize)
    : PortCore(std::move(name), std::move(options)), handler_(std::move(handler)), serialize_(serialize) {}

RpcServer::~RpcServer() { close(); }

std::optional<Bottle> RpcServer::on_data(const Bottle& data, const std::optional<Stamp>&, const std::string& sender,
                                         bool) {
  ++requests_;
  try {
    if (serialize_) {
      std::lock_guard<std::mutex> lock(mutex_);
      return handler_(data);
    }
    return handler_(data);
  } catch (const std::exception& e) {
    core::log().warn("yarp: {}: request from {} failed: {}", name(), sender, e.what());
    return Bottle{Value::vocab32("fail"), Value::string(e.what())};
  }
}

}  // namespace periskin::yarp
