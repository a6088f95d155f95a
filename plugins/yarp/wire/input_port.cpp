// InputPort: queued or callback delivery of received messages (input_port.h).
#include "plugins/yarp/wire/input_port.h"

#include <chrono>

#include "engine/core/error.h"
#include "engine/core/log.h"
#include "plugins/yarp/wire/message.h"
#include "plugins/yarp/wire/wire_error.h"

namespace periskin::yarp {

InputPort::InputPort(std::string name, PortOptions options) : PortCore(std::move(name), std::move(options)) {}

InputPort::~InputPort() { close(); }

void InputPort::set_callback(Callback callback, bool keep_queue) {
  callback_ = std::move(callback);
  keep_queue_ = keep_queue;
}

std::optional<Bottle> InputPort::on_data(const Bottle& data, const std::optional<Stamp>& stamp,
                                         const std::string& sender, bool) {
  ++received_;
  Message m{data, stamp, sender};
  if (callback_) {
    try {
      callback_(m);
    } catch (const std::exception& e) {
      core::log().warn("yarp: {}: callback failed: {}", name(), e.what());
    }
    if (!keep_queue_) return std::nullopt;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (queue_.size() >= std::max<std::size_t>(1, options().max_input_queue)) {
      queue_.pop_front();
      ++dropped_;
    }
    queue_.push_back(std::move(m));
  }
  arrived_.notify_one();
  return std::nullopt;  // a plain reader answers a 'd' with just the ack, as `yarp read`
}

std::optional<Message> InputPort::read() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (queue_.empty()) return std::nullopt;
  Message m = std::move(queue_.front());
  queue_.pop_front();
  return m;
}

std::optional<Message> InputPort::read_wait(int timeout_ms) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (!arrived_.wait_for(lock, std::chrono::milliseconds(timeout_ms), [&] { return !queue_.empty(); })) {
    return std::nullopt;
  }
  Message m = std::move(queue_.front());
  queue_.pop_front();
  return m;
}

std::size_t InputPort::pending() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return queue_.size();
}

void InputPort::on_close() { arrived_.notify_all(); }

void InputPort::connect_from(const std::string& source, Carrier carrier) {
  const std::optional<Contact> c = lookup(source);
  if (!c) throw core::Error("yarp: " + name() + ": cannot read from " + source + ": port not registered");
  Contact s = *c;
  s.name = source;
  connect_from(s, carrier);
}

void InputPort::connect_from(const Contact& source, Carrier carrier) {
  if (carrier != Carrier::kTcp && carrier != Carrier::kFastTcp) {
    throw core::InputError(std::string("yarp: reverse connections use tcp or fast_tcp, not ") + to_string(carrier));
  }
  if (!is_open()) throw core::Error("yarp: port " + name() + " is not open");
  const int timeout = options().io_timeout_ms;
  Socket s = Socket::connect(source.host, source.port, timeout);
  try {
    s.send_all(encode_connection_header(carrier, name()), timeout);
    SocketSource src(s, timeout, false);
    decode_header_reply(src);
    s.send_all(encode_command_message(PortCommand::reverse()), timeout);
    if (carrier_has_acks(carrier)) decode_ack(src);
  } catch (const WireError& e) {
    throw core::Error("yarp: " + name() + ": reverse connection to " + source.name + " failed: " + e.what());
  }
  // The source now writes index+payload messages to us and expects our acks: serve them.
  ConnectionHeader h;
  h.carrier = carrier;
  h.sender = source.name;
  const bool ok = listener_.adopt(std::move(s), [this, h](Socket& sock) {
    SocketSource src(sock, options().io_timeout_ms);
    serve_messages(sock, src, h);
  });
  if (!ok) throw core::Error("yarp: " + name() + ": too many connections to read from " + source.name);
}

}  // namespace periskin::yarp
