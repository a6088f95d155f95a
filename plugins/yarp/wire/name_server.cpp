// The in-process YARP name server (name_server.h).
#include "plugins/yarp/wire/name_server.h"

#include <cstdlib>
#include <set>

#include "engine/core/log.h"
#include "plugins/yarp/wire/bottle_codec.h"
#include "plugins/yarp/wire/bottle_text.h"
#include "plugins/yarp/wire/message.h"
#include "plugins/yarp/wire/name_protocol.h"
#include "plugins/yarp/wire/wire_error.h"

namespace periskin::yarp {

namespace {

std::string join(const std::vector<std::string>& w, std::size_t from) {
  std::string s;
  for (std::size_t i = from; i < w.size(); ++i) {
    if (i > from) s.push_back(' ');
    s += w[i];
  }
  return s;
}

// A command Bottle as words: strings and vocabs as they are, numbers printed.
std::vector<std::string> words_of(const Bottle& b) {
  std::vector<std::string> w;
  for (const auto& v : b) {
    if (v.is_string()) w.push_back(v.as_string());
    else if (v.is_vocab()) w.push_back(v.as_vocab());
    else if (v.is_list()) w.push_back(v.as_list().to_string());
    else w.push_back(format_value(v));
  }
  return w;
}

Bottle entry(const Contact& c) {
  return Bottle{Value::string("port"),
                Value::list(Bottle{Value::string("name"), Value::string(c.name)}),
                Value::list(Bottle{Value::string("ip"), Value::string(c.host)}),
                Value::list(Bottle{Value::string("port_number"), Value::int32(c.port)}),
                Value::list(Bottle{Value::string("carrier"), Value::string(c.carrier)})};
}

}  // namespace

std::optional<Bottle> NameServer::handle_bot(const std::vector<std::string>& w) const {
  if (w.size() < 2 || w[0] != "bot") return std::nullopt;
  std::lock_guard<std::mutex> lock(mutex_);
  if (w[1] == "query" && w.size() >= 3) {
    auto it = ports_.find(w[2]);
    if (it == ports_.end()) {
      return Bottle{Value::string("port"),
                    Value::list(Bottle{Value::string("error"), Value::int32(-2), Value::string("port not known")})};
    }
    return entry(it->second);
  }
  if (w[1] == "list") {
    Bottle reply{Value::string("ports")};
    for (const auto& [name, c] : ports_) {
      if (c.carrier != "mcast") reply.add(Value::list(entry(c)));
    }
    return reply;
  }
  return std::nullopt;
}

void NameServer::serve_as_port(Socket& s, SocketSource& src, const ConnectionHeader& h) {
  const bool text = carrier_is_text(h.carrier);
  for (;;) {
    // Idle connections may wait (stop() wakes them); a started message must be quick.
    if (!src.has_buffered() && !s.wait_readable(-1)) continue;
    PortCommand cmd;
    std::optional<Bottle> bottle;
    if (text) {
      const std::string line = src.read_line(options_.limits.max_line_bytes);
      if (line.empty()) continue;
      cmd = parse_text_command(line);
      if (cmd.is_data() || cmd.ch == 'a') bottle = parse_text(src.read_line(options_.limits.max_line_bytes));
    } else {
      Payload p = decode_payload(read_framed_payload(src, options_.limits), WireVersion::kYarp3, options_.limits);
      cmd = p.command;
      bottle = std::move(p.bottle);
    }
    Bytes out;
    if (cmd.ch == 'a') {
      const auto w = words_of(*bottle);
      const Bottle reply = !w.empty() && w[0] == "ver"
                               ? Bottle{Value::vocab32("ver"), Value::int32(1), Value::int32(2), Value::int32(3)}
                               : Bottle{Value::vocab32("fail")};
      if (text) put_text(out, format_text(reply) + "\r\n");
      else append_bottle(out, reply);
    } else if (cmd.is_data()) {
      const auto w = words_of(*bottle);
      if (auto b = handle_bot(w)) {
        if (text) put_text(out, format_text(*b) + "\r\n");
        else append_bottle(out, *b);
      } else {
        // yarpserver answers everything else in the legacy text form, even here.
        std::vector<std::string> words = w;
        if (!words.empty() && words[0] == "bot") words.erase(words.begin());
        for (const auto& line : handle(words, s.peer_ip())) put_text(out, line + "\r\n");
      }
    } else if (cmd.ch != 'q') {
      throw WireError(std::string("name server: unsupported PortCommand '") + cmd.ch + "'");
    }
    if (h.carrier == Carrier::kTextAck) put_text(out, "<ACK>\r\n");
    else if (h.carrier == Carrier::kTcp) {
      const Bytes ack = encode_ack();
      out.insert(out.end(), ack.begin(), ack.end());
    }
    if (!out.empty()) s.send_all(out, options_.timeout_ms);
    if (cmd.ch == 'q') return;
  }
}

NameServer::NameServer(NameServerOptions options)
    : options_(std::move(options)), listener_("name server", options_.max_connections) {}

NameServer::~NameServer() { stop(); }

void NameServer::start() {
  listener_.start(options_.host, options_.port, [this](Socket& s) { serve(s); });
  std::lock_guard<std::mutex> lock(mutex_);
  ports_["/root"] = Contact{"/root", options_.host, listener_.port(), "tcp"};
  ports_["fallback"] = Contact{"fallback", "224.2.1.1", listener_.port(), "mcast"};
  core::log().info("yarp: name server listening on {}:{}", options_.host, listener_.port());
}

void NameServer::stop() { listener_.stop(); }

void NameServer::serve(Socket& s) {
  SocketSource src(s, options_.timeout_ms);
  try {
    const ConnectionHeader h = decode_connection_header(src, options_.limits);
    if (h.carrier != Carrier::kNameServer) {
      s.send_all(encode_header_reply(h.carrier, listener_.port(), h.sender), options_.timeout_ms);
      serve_as_port(s, src, h);
      return;
    }
    const auto words = read_name_command(src, options_.limits);
    std::string reply;
    for (const auto& line : handle(words, s.peer_ip())) reply += line + "\r\n";
    s.send_all(reply.data(), reply.size(), options_.timeout_ms);
  } catch (const WireError& e) {
    core::log().warn("yarp: name server: closing a connection: {}", e.what());
  }
}

std::optional<Contact> NameServer::lookup(const std::string& name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = ports_.find(name);
  if (it == ports_.end()) return std::nullopt;
  return it->second;
}

int NameServer::assign_port_locked() {
  std::set<int> used;
  for (const auto& [name, c] : ports_) used.insert(c.port);
  const int base = listener_.port();
  for (int p = base + 2; p <= base + options_.max_assigned && p < 65536; ++p) {
    if (!used.count(p)) return p;
  }
  return 0;
}

std::vector<std::string> NameServer::handle(const std::vector<std::string>& w, const std::string& peer_ip) {
  const std::string end = kNameServerEnd;
  if (w.empty()) return {end};
  const std::string& cmd = w[0];
  std::lock_guard<std::mutex> lock(mutex_);

  if (cmd == "query" && w.size() >= 2) {
    auto it = ports_.find(w[1]);
    if (it == ports_.end()) return {end};
    return {format_registration(it->second), end};
  }
  if (cmd == "register" && w.size() >= 2) {
    // register PORT [CARRIER [IP [N [TYPE]]]]
    Contact c;
    c.name = w[1];
    c.carrier = (w.size() > 2 && w[2] != "...") ? w[2] : "tcp";
    c.host = (w.size() > 3 && w[3] != "...") ? w[3] : (peer_ip.empty() ? options_.host : peer_ip);
    int port = -1;
    if (w.size() > 4 && w[4] != "...") port = std::atoi(w[4].c_str());
    ports_.erase(c.name);  // registering an existing name replaces it
    c.port = port > 0 && port < 65536 ? port : assign_port_locked();
    ports_[c.name] = c;
    core::log().debug("yarp: name server: registered {}", format_registration(c));
    return {format_registration(c), end};
  }
  if (cmd == "unregister" && w.size() >= 2) {
    ports_.erase(w[1]);
    properties_.erase(w[1]);
    return {end};
  }
  if (cmd == "list") {
    std::vector<std::string> out;
    for (const auto& [name, c] : ports_) out.push_back(format_registration(c));
    out.push_back(end);
    return out;
  }
  if (cmd == "set" && w.size() >= 3) {
    auto& values = properties_[w[1]][w[2]];
    values.assign(w.begin() + 3, w.end());
    return {"port " + w[1] + " property " + w[2] + " = " + join(w, 3), end};
  }
  if (cmd == "get" && w.size() >= 3) {
    std::vector<std::string> values;
    auto p = properties_.find(w[1]);
    if (p != properties_.end()) {
      auto v = p->second.find(w[2]);
      if (v != p->second.end()) values = v->second;
    }
    return {"port " + w[1] + " property " + w[2] + " = " + join(values, 0), end};
  }
  if (cmd == "check" && w.size() >= 4) {
    bool present = false;
    auto p = properties_.find(w[1]);
    if (p != properties_.end()) {
      auto v = p->second.find(w[2]);
      if (v != p->second.end()) {
        for (const auto& x : v->second) present = present || x == w[3];
      }
    }
    return {"port " + w[1] + " property " + w[2] + " value " + w[3] + " present " +
                (present ? "true" : "false"),
            end};
  }
  if (cmd == "route" && w.size() >= 3) {
    auto it = ports_.find(w[2]);
    const std::string carrier = it != ports_.end() ? it->second.carrier : "tcp";
    return {"port " + w[1] + " route " + w[2] + " = " + carrier + ":/" + w[2], end};
  }
  if (cmd == "announce") return {"[ok]"};
  if (cmd == "help") {
    return {"Here are some ways to use the name server:",
            "NAME_SERVER register PORT [CARRIER [IP [N]]]", "NAME_SERVER query PORT",
            "NAME_SERVER unregister PORT", "NAME_SERVER list", end};
  }
  return {end};
}

}  // namespace periskin::yarp
