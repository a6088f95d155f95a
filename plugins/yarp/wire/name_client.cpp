// Name-server client (name_client.h).
#include "plugins/yarp/wire/name_client.h"

#include "engine/core/error.h"
#include "plugins/yarp/wire/name_protocol.h"
#include "plugins/yarp/wire/socket.h"

namespace periskin::yarp {

std::vector<std::string> NameClient::command(const std::string& text) const {
  if (text.find_first_of("\r\n") != std::string::npos) {
    throw core::InputError("yarp: a name-server command is one line");
  }
  Socket s = Socket::connect(host_, port_, timeout_ms_);
  s.send_all(encode_name_command(text), timeout_ms_);
  SocketSource src(s, timeout_ms_);
  return read_name_reply(src);
}

std::optional<Contact> NameClient::query(const std::string& port_name) const {
  for (const auto& line : command(name_query_command(port_name))) {
    if (auto c = parse_registration(line)) return c;
  }
  return std::nullopt;
}

Contact NameClient::register_port(const std::string& port_name, const std::string& carrier,
                                  const std::string& host, int tcp_port) const {
  for (const auto& line : command(name_register_command(port_name, carrier, host, tcp_port))) {
    if (auto c = parse_registration(line)) return *c;
  }
  throw core::Error("yarp: name server " + host_ + ":" + std::to_string(port_) +
                    " did not confirm the registration of " + port_name);
}

void NameClient::unregister(const std::string& port_name) const {
  command(name_unregister_command(port_name));
}

}  // namespace periskin::yarp
