// Name-server text protocol (name_protocol.h).
#include "plugins/yarp/wire/name_protocol.h"

#include <cstdlib>

#include "plugins/yarp/wire/wire_error.h"

namespace periskin::yarp {

Bytes encode_name_command(const std::string& command) {
  Bytes out;
  put_text(out, "NAME_SERVER " + command + "\n");
  return out;
}

Bytes encode_name_command_crlf(const std::string& command) {
  Bytes out;
  put_text(out, "NAME_SERVER " + command + "\r\n");
  return out;
}

std::string name_query_command(const std::string& port) { return "query " + port; }

std::string name_register_command(const std::string& port, const std::string& carrier,
                                  const std::string& host, int tcp_port) {
  return "register " + port + " " + carrier + " " + host + " " + std::to_string(tcp_port);
}

std::string name_unregister_command(const std::string& port) { return "unregister " + port; }

std::vector<std::string> read_name_reply(ByteSource& src, const DecodeLimits& limits) {
  std::vector<std::string> lines;
  for (;;) {
    std::string line = src.read_line(limits.max_line_bytes);
    const bool last = line.rfind("***", 0) == 0 || line.rfind("[", 0) == 0;
    lines.push_back(std::move(line));
    if (last) return lines;
    if (lines.size() > 100000) throw WireError("name-server reply longer than 100000 lines");
  }
}

std::string format_registration(const Contact& c) {
  return "registration name " + c.name + " ip " + c.host + " port " + std::to_string(c.port) +
         " type " + c.carrier;
}

std::vector<std::string> split_words(std::string_view line) {
  std::vector<std::string> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) words.emplace_back(line.substr(start, i - start));
  }
  return words;
}

std::optional<Contact> parse_registration(std::string_view line) {
  const auto w = split_words(line);
  if (w.size() < 9 || w[0] != "registration" || w[1] != "name" || w[3] != "ip" || w[5] != "port" ||
      w[7] != "type") {
    return std::nullopt;
  }
  char* end = nullptr;
  const long port = std::strtol(w[6].c_str(), &end, 10);
  if (*end != '\0' || port < 0 || port > 65535) return std::nullopt;
  return Contact{w[2], w[4], static_cast<int>(port), w[8]};
}

std::vector<std::string> read_name_command(ByteSource& src, const DecodeLimits& limits) {
  std::uint8_t ver[4];
  src.read(ver, 4);
  if (ver[0] != 'V' || ver[1] != 'E' || ver[2] != 'R' || ver[3] != ' ') {
    throw WireError("expected 'NAME_SERVER ', got 'NAME_SER" + std::string(ver, ver + 4) + "'");
  }
  const std::string line = src.read_line(limits.max_line_bytes);
  auto words = split_words(line);
  if (words.empty()) throw WireError("empty name-server command");
  return words;
}

}  // namespace periskin::yarp
