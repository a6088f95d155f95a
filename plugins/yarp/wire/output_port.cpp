// OutputPort: per-connection sender threads with bounded queues (output_port.h).
#include "plugins/yarp/wire/output_port.h"

#include <algorithm>
#include <chrono>

#include "engine/core/error.h"
#include "engine/core/log.h"
#include "plugins/yarp/wire/message.h"
#include "plugins/yarp/wire/wire_error.h"

namespace periskin::yarp {

struct OutputPort::Connection {
  std::string target;
  Carrier carrier = Carrier::kTcp;
  std::condition_variable wake;  // guarded by OutputPort::mutex_
  std::deque<std::shared_ptr<const Bytes>> queue;
  bool in_flight = false;
  bool closing = false;
};

namespace {

// Splits "tcp://r" into carrier "tcp" and name "/r"; a plain "/r" keeps the default.
std::pair<std::string, std::string> split_route(const std::string& route, const std::string& fallback) {
  const auto pos = route.find(":/");
  if (pos == std::string::npos || route[0] == '/') return {fallback, route};
  return {route.substr(0, pos), route.substr(pos + 2)};
}

std::string word_at(const Bottle& b, std::size_t i) {
  if (i >= b.size()) return "";
  if (b[i].is_vocab()) return b[i].as_vocab();
  if (b[i].is_string()) return b[i].as_string();
  return "";
}

}  // namespace

OutputPort::OutputPort(std::string name, PortOptions options) : PortCore(std::move(name), std::move(options)) {}

OutputPort::~OutputPort() { close(); }

void OutputPort::connect(const std::string& target, Carrier carrier) {
  const std::optional<Contact> c = lookup(target);
  if (!c) throw core::Error("yarp: " + name() + ": cannot connect to " + target + ": port not registered");
  Contact t = *c;
  t.name = target;
  connect(t, carrier);
}

void OutputPort::connect(const Contact& target, Carrier carrier) {
  if (carrier != Carrier::kTcp && carrier != Carrier::kFastTcp) {
    throw core::InputError(std::string("yarp: output connections use tcp or fast_tcp, not ") + to_string(carrier));
  }
  if (!is_open()) throw core::Error("yarp: port " + name() + " is not open");
  {
    // Connecting twice to the same port is a no-op, as in YARP.
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& c : connections_) {
      if (!target.name.empty() && c->target == target.name && !c->closing) return;
    }
  }
  const int timeout = options().io_timeout_ms;
  Socket s = Socket::connect(target.host, target.port, timeout);
  try {
    s.send_all(encode_connection_header(carrier, name()), timeout);
    SocketSource src(s, timeout, false);
    decode_header_reply(src);
  } catch (const WireError& e) {
    throw core::Error("yarp: " + name() + ": handshake with " + target.name + " failed: " + e.what());
  }
  auto c = add_connection(target.name.empty() ? target.host + ":" + std::to_string(target.port) : target.name,
                          carrier);
  const bool ok = listener_.adopt(std::move(s), [this, c](Socket& sock) { run_connection(c, sock, false); });
  if (!ok) {
    remove_connection(c);
    throw core::Error("yarp: " + name() + ": too many connections to add " + target.name);
  }
  core::log().debug("yarp: {} connected to {} over {}", name(), target.name, to_string(carrier));
}

std::shared_ptr<OutputPort::Connection> OutputPort::add_connection(const std::string& target, Carrier carrier) {
  auto c = std::make_shared<Connection>();
  c->target = target;
  c->carrier = carrier;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    connections_.push_back(c);
  }
  changed_.notify_all();
  return c;
}

void OutputPort::remove_connection(const std::shared_ptr<Connection>& c) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    connections_.erase(std::remove(connections_.begin(), connections_.end(), c), connections_.end());
  }
  changed_.notify_all();
}

void OutputPort::run_connection(const std::shared_ptr<Connection>& c, Socket& socket, bool) {
  const int timeout = options().io_timeout_ms;
  const bool acks = carrier_has_acks(c->carrier);
  SocketSource src(socket, timeout);
  bool closing = false;
  try {
    for (;;) {
      std::shared_ptr<const Bytes> msg;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        c->wake.wait(lock, [&] { return !c->queue.empty() || c->closing; });
        if (c->closing) {
          closing = true;
          break;
        }
        msg = std::move(c->queue.front());
        c->queue.pop_front();
        c->in_flight = true;
      }
      socket.send_all(*msg, timeout);
      if (acks) decode_ack(src);
      {
        std::lock_guard<std::mutex> lock(mutex_);
        c->in_flight = false;
      }
      ++sent_;
      changed_.notify_all();
    }
    // Orderly close: "q", then its ack.
    socket.send_all(encode_command_message(PortCommand::close()), timeout);
    if (acks) decode_ack(src);
  } catch (const std::exception& e) {
    if (closing) {
      core::log().debug("yarp: {}: closing {}: {}", name(), c->target, e.what());
    } else {
      core::log().warn("yarp: {}: dropping the connection to {}: {}", name(), c->target, e.what());
    }
  }
  remove_connection(c);
}

bool OutputPort::disconnect(const std::string& target) {
  std::unique_lock<std::mutex> lock(mutex_);
  bool found = false;
  for (auto& c : connections_) {
    if (c->target == target) {
      found = true;
      c->closing = true;
      c->queue.clear();
      c->wake.notify_all();
    }
  }
  if (found) {
    changed_.wait_for(lock, std::chrono::milliseconds(options().io_timeout_ms), [&] {
      return std::none_of(connections_.begin(), connections_.end(),
                          [&](const auto& c) { return c->target == target; });
    });
  }
  return found;
}

std::vector<std::string> OutputPort::connections() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> out;
  for (const auto& c : connections_) {
    if (!c->closing) out.push_back(c->target);
  }
  return out;
}

bool OutputPort::wait_for_connections(std::size_t n, int timeout_ms) const {
  std::unique_lock<std::mutex> lock(mutex_);
  return changed_.wait_for(lock, std::chrono::milliseconds(timeout_ms), [&] {
    return static_cast<std::size_t>(std::count_if(connections_.begin(), connections_.end(),
                                                  [](const auto& c) { return !c->closing; })) >= n;
  });
}

std::size_t OutputPort::write(const Bottle& b, const std::optional<Stamp>& stamp) {
  ++written_;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (connections_.empty()) return 0;
  }
  return write_framed(std::make_shared<const Bytes>(encode_bottle_message(b, stamp, false, options().version)));
}

std::size_t OutputPort::write_vector(const double* values, std::size_t n, const std::optional<Stamp>& stamp) {
  ++written_;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (connections_.empty()) return 0;
  }
  return write_framed(std::make_shared<const Bytes>(encode_vector_message(values, n, stamp, options().version)));
}

std::size_t OutputPort::write_framed(std::shared_ptr<const Bytes> message) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::size_t n = 0;
  const std::size_t bound = std::max<std::size_t>(1, options().max_queue);
  for (auto& c : connections_) {
    if (c->closing) continue;
    if (c->queue.size() >= bound) {
      c->queue.pop_front();
      ++dropped_;
    }
    c->queue.push_back(message);
    c->wake.notify_one();
    ++queued_;
    ++n;
  }
  return n;
}

OutputStats OutputPort::stats() const {
  OutputStats s;
  s.written = written_;
  s.queued = queued_;
  s.sent = sent_;
  s.dropped = dropped_;
  std::lock_guard<std::mutex> lock(mutex_);
  s.connections = connections_.size();
  return s;
}

bool OutputPort::flush(int timeout_ms) const {
  std::unique_lock<std::mutex> lock(mutex_);
  return changed_.wait_for(lock, std::chrono::milliseconds(timeout_ms), [&] {
    return std::all_of(connections_.begin(), connections_.end(),
                       [](const auto& c) { return c->queue.empty() && !c->in_flight; });
  });
}

bool OutputPort::on_reverse(Socket& socket, const ConnectionHeader& header) {
  auto c = add_connection(header.sender, header.carrier);
  core::log().debug("yarp: {}: {} reversed its connection; it now reads from us", name(), header.sender);
  run_connection(c, socket, false);
  return true;
}

void OutputPort::on_close() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (auto& c : connections_) {
    c->closing = true;
    c->queue.clear();
    c->wake.notify_all();
  }
  // Give the sender threads a moment to say "q" before the sockets are shut down.
  changed_.wait_for(lock, std::chrono::milliseconds(500), [&] { return connections_.empty(); });
}

std::optional<Bottle> OutputPort::on_admin(const Bottle& command, const std::string&) {
  const std::string verb = word_at(command, 0);
  if (verb == "add") {
    const auto [carrier_name, target] = split_route(word_at(command, 1), word_at(command, 2).empty() ? "tcp" : word_at(command, 2));
    const std::string route = carrier_name + ":/" + target;
    try {
      const Carrier carrier = parse_carrier(carrier_name);
      connect(target, carrier);
      return Bottle{Value::int32(0), Value::string("Added connection from " + name() + " to " + route + "\r\n")};
    } catch (const std::exception& e) {
      return Bottle{Value::int32(-1), Value::string(std::string("Failed to add connection: ") + e.what() + "\r\n")};
    }
  }
  if (verb == "del") {
    const std::string target = split_route(word_at(command, 1), "tcp").second;
    if (disconnect(target)) {
      return Bottle{Value::int32(0), Value::string("Removed connection from " + name() + " to " + target + "\r\n")};
    }
    return Bottle{Value::int32(-1), Value::string("Could not find an outgoing connection to " + target + "\r\n")};
  }
  if (verb == "list" && word_at(command, 1) == "out") {
    const std::string who = word_at(command, 2);
    Bottle reply;
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& c : connections_) {
      if (c->closing) continue;
      if (who.empty()) {
        reply.add_string(c->target);
      } else if (c->target == who) {
        reply.add(Value::list(Bottle{Value::string("from"), Value::string(name())}));
        reply.add(Value::list(Bottle{Value::string("to"), Value::string(who)}));
        reply.add(Value::list(Bottle{Value::string("carrier"), Value::string(to_string(c->carrier))}));
        break;
      }
    }
    return reply;
  }
  return std::nullopt;
}

}  // namespace periskin::yarp
