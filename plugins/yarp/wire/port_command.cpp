// PortCommand codec (port_command.h).
#include "plugins/yarp/wire/port_command.h"

#include "plugins/yarp/wire/wire_error.h"

namespace periskin::yarp {

std::optional<Stamp> PortCommand::stamp() const {
  if (!is_data() || argument.empty()) return std::nullopt;
  return parse_stamp(argument);
}

PortCommand PortCommand::data(bool reply) { return PortCommand{reply ? 'd' : 'D', "", false}; }

PortCommand PortCommand::data_with_stamp(bool reply, const Stamp& s) {
  return PortCommand{reply ? 'd' : 'D', format_stamp(s), true};
}

PortCommand PortCommand::admin() { return PortCommand{'a', "", false}; }
PortCommand PortCommand::reverse() { return PortCommand{'r', "", false}; }
PortCommand PortCommand::close() { return PortCommand{'q', "", true}; }

void append_port_command(Bytes& out, const PortCommand& cmd) {
  if (!cmd.string_form && cmd.argument.empty()) {
    put_i32(out, 0);
    put_u8(out, '~');
    put_u8(out, static_cast<std::uint8_t>(cmd.ch));
    put_u8(out, 0);
    put_u8(out, 1);
    return;
  }
  // ch = 0, then "<ch> <argument>" with its NUL.
  std::string text(1, cmd.ch);
  if (!cmd.argument.empty()) text += " " + cmd.argument;
  put_i32(out, static_cast<std::int32_t>(text.size() + 1));
  put_u8(out, '~');
  put_u8(out, 0);
  put_u8(out, 0);
  put_u8(out, 1);
  put_text(out, text);
  put_u8(out, 0);
}

Bytes encode_port_command(const PortCommand& cmd) {
  Bytes out;
  append_port_command(out, cmd);
  return out;
}

PortCommand decode_port_command(ByteSource& src, const DecodeLimits& limits) {
  std::uint8_t b[8];
  src.read(b, 8);
  const std::int32_t len = get_i32(b);
  if (b[4] != '~' || b[6] != 0 || b[7] != 1) {
    throw WireError("bad PortCommand " + hex_bytes(b, 8));
  }
  PortCommand cmd;
  if (b[5] != 0) {
    if (len != 0) throw WireError("PortCommand '" + std::string(1, char(b[5])) + "' with a string");
    cmd.ch = static_cast<char>(b[5]);
    return cmd;
  }
  if (len <= 0 || static_cast<std::size_t>(len) > limits.max_line_bytes) {
    throw WireError("PortCommand string length " + std::to_string(len) + " out of range");
  }
  std::string text = src.read_string(static_cast<std::size_t>(len));
  if (text.back() != '\0') throw WireError("PortCommand string is not NUL-terminated");
  text.pop_back();
  if (text.empty()) throw WireError("empty PortCommand string");
  cmd.string_form = true;
  cmd.ch = text[0];
  std::size_t start = 1;
  if (start < text.size() && text[start] == ' ') ++start;
  cmd.argument = text.substr(start);
  return cmd;
}

PortCommand parse_text_command(const std::string& line) {
  PortCommand cmd;
  if (line.empty()) throw WireError("empty text PortCommand");
  cmd.ch = line[0];
  std::size_t start = 1;
  if (start < line.size() && line[start] == ' ') ++start;
  cmd.argument = line.substr(start);
  return cmd;
}

}  // namespace periskin::yarp
