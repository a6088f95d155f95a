// The shared machinery of all ports (port_core.h).
#include "plugins/yarp/wire/port_core.h"

#include "engine/core/error.h"
#include "engine/core/log.h"
#include "plugins/yarp/wire/bottle_codec.h"
#include "plugins/yarp/wire/bottle_text.h"
#include "plugins/yarp/wire/message.h"
#include "plugins/yarp/wire/name_client.h"
#include "plugins/yarp/wire/wire_error.h"

namespace periskin::yarp {

namespace {

// A vocab or string element as text ("" otherwise).
std::string word(const Bottle& b, std::size_t i) {
  if (i >= b.size()) return "";
  const Value& v = b[i];
  if (v.is_vocab()) return v.as_vocab();
  if (v.is_string()) return v.as_string();
  return "";
}

}  // namespace

PortCore::PortCore(std::string name, PortOptions options)
    : listener_("port " + name, options.max_connections), name_(std::move(name)), options_(std::move(options)) {
  if (name_.empty() || name_[0] != '/') {
    throw core::InputError("yarp: a port name starts with '/': '" + name_ + "'");
  }
}

PortCore::~PortCore() { listener_.stop(); }

Contact PortCore::contact() const {
  std::string host = options_.advertise_host;
  if (host.empty()) host = options_.host == "0.0.0.0" || options_.host.empty() ? "127.0.0.1" : options_.host;
  return Contact{name_, host, port(), "tcp"};
}

void PortCore::open() {
  if (listener_.running()) return;
  listener_.start(options_.host, options_.port, [this](Socket& s) { serve_connection(s); });
  on_open();
  if (options_.name_server) {
    try {
      const Contact c = contact();
      NameClient(options_.name_server->host, options_.name_server->port)
          .register_port(name_, "tcp", c.host, c.port);
      registered_ = true;
    } catch (...) {
      on_close();
      listener_.stop();
      throw;
    }
  }
  core::log().debug("yarp: port {} open on {}:{}", name_, options_.host, port());
}

void PortCore::close() {
  if (registered_) {
    registered_ = false;
    try {
      NameClient(options_.name_server->host, options_.name_server->port).unregister(name_);
    } catch (const std::exception& e) {
      core::log().warn("yarp: port {}: could not unregister: {}", name_, e.what());
    }
  }
  on_close();
  listener_.stop();
}

std::set<std::string> PortCore::input_names() const {
  std::lock_guard<std::mutex> lock(inputs_mutex_);
  return std::set<std::string>(inputs_.begin(), inputs_.end());
}

std::optional<Contact> PortCore::lookup(const std::string& port_name) const {
  if (!options_.name_server) {
    throw core::Error("yarp: port " + name_ + " has no name server configured to find " + port_name);
  }
  return NameClient(options_.name_server->host, options_.name_server->port).query(port_name);
}

std::optional<Bottle> PortCore::on_data(const Bottle&, const std::optional<Stamp>&, const std::string&, bool) {
  return std::nullopt;
}

std::optional<Bottle> PortCore::on_admin(const Bottle&, const std::string&) { return std::nullopt; }

bool PortCore::on_reverse(Socket&, const ConnectionHeader&) { return false; }

void PortCore::serve_connection(Socket& socket) {
  SocketSource src(socket, options_.handshake_timeout_ms);
  ConnectionHeader header;
  try {
    header = decode_connection_header(src, options_.limits);
    if (header.carrier == Carrier::kNameServer) {
      throw WireError("a NAME_SERVER command was sent to a port, not to the name server");
    }
    socket.send_all(encode_header_reply(header.carrier, port(), header.sender), options_.io_timeout_ms);
  } catch (const ConnectionClosed& e) {
    core::log().debug("yarp: port {}: peer left during the handshake: {}", name_, e.what());
    return;
  } catch (const WireError& e) {
    ++protocol_errors_;
    core::log().warn("yarp: port {}: closing a connection from {}: {}", name_, socket.peer_ip(), e.what());
    return;
  }
  serve_messages(socket, src, header);
}

void PortCore::serve_messages(Socket& socket, SocketSource& src, const ConnectionHeader& header) {
  // Track the sender for [list] [in] while the connection lasts.
  struct InputGuard {
    PortCore& core;
    std::multiset<std::string>::iterator it;
    bool listed = true;
    InputGuard(PortCore& c, const std::string& n) : core(c) {
      std::lock_guard<std::mutex> lock(core.inputs_mutex_);
      it = core.inputs_.insert(n);
    }
    void release() {
      std::lock_guard<std::mutex> lock(core.inputs_mutex_);
      if (listed) core.inputs_.erase(it);
      listed = false;
    }
    ~InputGuard() { release(); }
  } guard(*this, header.sender);

  const bool text = carrier_is_text(header.carrier);
  const int timeout = options_.io_timeout_ms;
  try {
    for (;;) {
      // Wait, without a deadline, for the next message; then it must arrive in time.
      if (!src.has_buffered() && !socket.wait_readable(-1)) continue;
      src.set_timeout(timeout);
      PortCommand cmd;
      std::optional<Bottle> bottle;
      if (text) {
        const std::string line = src.read_line(options_.limits.max_line_bytes);
        if (line.empty()) continue;
        cmd = parse_text_command(line);
        if (cmd.ch == 'd' || cmd.ch == 'D' || cmd.ch == 'a') {
          bottle = parse_text(src.read_line(options_.limits.max_line_bytes), options_.version, options_.limits);
        }
      } else {
        const Bytes payload = read_framed_payload(src, options_.limits);
        Payload p = decode_payload(payload, options_.version, options_.limits);
        cmd = std::move(p.command);
        bottle = std::move(p.bottle);
      }

      if (cmd.ch == 'r') {
        if (text) throw WireError("reverse connections need a tcp carrier");
        if (carrier_has_acks(header.carrier)) socket.send_all(encode_ack(), timeout);
        guard.release();  // from now on it is one of our outputs, not an input
        if (!on_reverse(socket, header)) {
          core::log().warn("yarp: port {}: {} asked for a reverse connection, which this port does not "
                           "support",
                           name_, header.sender);
        }
        return;
      }

      bool stop = false;
      const std::optional<Bottle> reply = dispatch(cmd, bottle, socket, header, stop);
      Bytes out;
      if (reply) {
        if (text) put_text(out, format_text(*reply) + "\r\n");
        else append_bottle(out, *reply, options_.version);
      } else if (text && cmd.ch == 'a') {
        put_text(out, "\r\n");
      }
      if (header.carrier == Carrier::kTextAck) put_text(out, "<ACK>\r\n");
      else if (header.carrier == Carrier::kTcp) {
        const Bytes ack = encode_ack();
        out.insert(out.end(), ack.begin(), ack.end());
      }
      if (!out.empty()) socket.send_all(out, timeout);
      if (stop) return;
    }
  } catch (const ConnectionClosed& e) {
    core::log().debug("yarp: port {}: {} disconnected: {}", name_, header.sender, e.what());
  } catch (const WireError& e) {
    ++protocol_errors_;
    core::log().warn("yarp: port {}: closing the connection from {}: {}", name_,
                     header.sender.empty() ? socket.peer_ip() : header.sender, e.what());
  }
}

std::optional<Bottle> PortCore::dispatch(const PortCommand& cmd, const std::optional<Bottle>& bottle,
                                         Socket&, const ConnectionHeader& header, bool& stop) {
  switch (cmd.ch) {
    case 'q': stop = true; return std::nullopt;
    case 'a': return admin(bottle ? *bottle : Bottle{}, header.sender);
    case 'd':
    case 'D': {
      std::optional<Bottle> reply = on_data(bottle ? *bottle : Bottle{}, cmd.stamp(), header.sender,
                                            cmd.wants_reply());
      if (!cmd.wants_reply()) return std::nullopt;
      return reply;
    }
    default:
      throw WireError(std::string("unsupported PortCommand '") + cmd.ch + "'");
  }
}

Bottle PortCore::admin(const Bottle& command, const std::string& sender) {
  const std::string verb = word(command, 0);
  if (verb == "ver") {
    return Bottle{Value::vocab32("ver"), Value::int32(1), Value::int32(2), Value::int32(3)};
  }
  if (verb == "help") {
    return Bottle{Value::vocab32("many"), Value::string("[ver]: protocol version"),
                  Value::string("[list] [in|out] [NAME]: connections"),
                  Value::string("[add] \"carrier://name\": connect this output to a port"),
                  Value::string("[del] NAME: remove a connection")};
  }
  if (verb == "list" && word(command, 1) == "in") {
    const std::string who = word(command, 2);
    const auto names = input_names();
    Bottle reply;
    if (who.empty()) {
      for (const auto& n : names) reply.add_string(n);
    } else if (names.count(who)) {
      reply.add(Value::list(Bottle{Value::string("from"), Value::string(who)}));
      reply.add(Value::list(Bottle{Value::string("to"), Value::string(name_)}));
      reply.add(Value::list(Bottle{Value::string("carrier"), Value::string("tcp")}));
    }
    return reply;
  }
  if (auto r = on_admin(command, sender)) return *r;
  return Bottle{Value::vocab32("fail")};
}

}  // namespace periskin::yarp
