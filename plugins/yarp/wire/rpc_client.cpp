// RpcClient and the admin helpers (rpc_client.h).
#include "plugins/yarp/wire/rpc_client.h"

#include "engine/core/error.h"
#include "plugins/yarp/wire/bottle_codec.h"
#include "plugins/yarp/wire/message.h"
#include "plugins/yarp/wire/wire_error.h"

namespace periskin::yarp {

namespace {

// A ByteSource that first returns some already-read bytes, then reads from another.
class PrefixedSource : public ByteSource {
 public:
  PrefixedSource(const std::uint8_t* prefix, std::size_t n, ByteSource& rest)
      : prefix_(prefix), n_(n), rest_(rest) {}
  void read(std::uint8_t* dst, std::size_t n) override {
    while (n > 0 && pos_ < n_) {
      *dst++ = prefix_[pos_++];
      --n;
    }
    if (n > 0) rest_.read(dst, n);
  }

 private:
  const std::uint8_t* prefix_;
  std::size_t n_;
  std::size_t pos_ = 0;
  ByteSource& rest_;
};

}  // namespace

RpcClient::RpcClient(const Contact& server, RpcClientOptions options)
    : server_(server), options_(std::move(options)) {
  if (options_.carrier != Carrier::kTcp && options_.carrier != Carrier::kFastTcp) {
    throw core::InputError(std::string("yarp: RPC clients use tcp or fast_tcp, not ") + to_string(options_.carrier));
  }
  socket_ = Socket::connect(server_.host, server_.port, options_.timeout_ms);
  try {
    socket_.send_all(encode_connection_header(options_.carrier, options_.sender), options_.timeout_ms);
    SocketSource src(socket_, options_.timeout_ms, false);
    decode_header_reply(src);
  } catch (const WireError& e) {
    socket_.close();
    throw core::Error("yarp: handshake with " + server_.name + " failed: " + e.what());
  }
}

RpcClient::~RpcClient() { close(); }

std::optional<Bottle> RpcClient::call(const Bottle& request) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!socket_.valid()) throw core::Error("yarp: RPC connection to " + server_.name + " is closed");
  try {
    const Bytes msg = options_.admin ? encode_admin_message(request, options_.version)
                                     : encode_bottle_message(request, std::nullopt, true, options_.version);
    socket_.send_all(msg, options_.timeout_ms);
    SocketSource src(socket_, options_.timeout_ms, false);
    const bool acks = carrier_has_acks(options_.carrier);
    std::uint8_t first[8];
    src.read(first, 8);
    // Only an ack: the server sent no reply (a plain reader).
    if (acks && is_ack(first)) return std::nullopt;
    PrefixedSource reply_src(first, 8, src);
    Bottle reply = decode_bottle(reply_src, options_.version, options_.limits);
    if (acks) decode_ack(src);
    return reply;
  } catch (...) {
    socket_.close();
    throw;
  }
}

void RpcClient::close() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!socket_.valid()) return;
  try {
    socket_.send_all(encode_command_message(PortCommand::close()), 500);
    if (carrier_has_acks(options_.carrier)) {
      SocketSource src(socket_, 500, false);
      decode_ack(src);
    }
  } catch (const std::exception&) {
    // The server may already be gone; closing is all that is left to do.
  }
  socket_.close();
}

Bottle admin_command(const Contact& port, const Bottle& command, int timeout_ms) {
  RpcClientOptions o;
  o.sender = "admin";
  o.admin = true;
  o.timeout_ms = timeout_ms;
  RpcClient client(port, o);
  std::optional<Bottle> reply = client.call(command);
  return reply ? *reply : Bottle{};
}

void connect_ports(const NameClient& names, const std::string& source, const std::string& target,
                   Carrier carrier) {
  const std::optional<Contact> src = names.query(source);
  if (!src) throw core::Error("yarp: cannot connect " + source + ": port not registered");
  const std::string route = std::string(to_string(carrier)) + ":/" + target;
  const Bottle reply = admin_command(*src, Bottle{Value::vocab32("add"), Value::string(route)});
  if (reply.empty() || !reply[0].is_int() || reply[0].as_int() != 0) {
    throw core::Error("yarp: " + source + " refused to connect to " + target + ": " + reply.to_string());
  }
}

bool disconnect_ports(const NameClient& names, const std::string& source, const std::string& target) {
  const std::optional<Contact> src = names.query(source);
  if (!src) throw core::Error("yarp: cannot disconnect " + source + ": port not registered");
  const Bottle reply = admin_command(*src, Bottle{Value::vocab32("del"), Value::string(target)});
  return !reply.empty() && reply[0].is_int() && reply[0].as_int() == 0;
}

}  // namespace periskin::yarp
