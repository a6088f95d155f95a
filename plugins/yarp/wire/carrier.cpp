// Carrier handshake codec (carrier.h).
#include "plugins/yarp/wire/carrier.h"

#include <cstring>

#include "engine/core/error.h"
#include "plugins/yarp/wire/wire_error.h"

namespace periskin::yarp {

namespace {

constexpr std::int32_t kTcpNumber = 7777 + 3 + 128;  // 7908
constexpr std::int32_t kFastTcpNumber = 7777 + 3;    // 7780

Bytes yarp_number(std::int32_t n) {
  Bytes b{'Y', 'A'};
  put_i32(b, n);
  b.push_back('R');
  b.push_back('P');
  return b;
}

}  // namespace

const char* to_string(Carrier c) {
  switch (c) {
    case Carrier::kTcp: return "tcp";
    case Carrier::kFastTcp: return "fast_tcp";
    case Carrier::kText: return "text";
    case Carrier::kTextAck: return "text_ack";
    case Carrier::kNameServer: return "name_ser";
  }
  return "?";
}

Carrier parse_carrier(const std::string& name) {
  if (name == "tcp") return Carrier::kTcp;
  if (name == "fast_tcp") return Carrier::kFastTcp;
  if (name == "text") return Carrier::kText;
  if (name == "text_ack") return Carrier::kTextAck;
  throw core::InputError("yarp: unsupported carrier '" + name +
                         "' (supported: tcp, fast_tcp, text, text_ack)");
}

bool carrier_has_acks(Carrier c) { return c == Carrier::kTcp || c == Carrier::kTextAck; }
bool carrier_is_text(Carrier c) { return c == Carrier::kText || c == Carrier::kTextAck; }

bool is_yarp_number(const std::uint8_t* b) {
  return b[0] == 'Y' && b[1] == 'A' && b[6] == 'R' && b[7] == 'P';
}

bool is_ack(const std::uint8_t* b) { return is_yarp_number(b) && get_i32(b + 2) == 0; }

Bytes carrier_magic(Carrier c) {
  switch (c) {
    case Carrier::kTcp: return yarp_number(kTcpNumber);
    case Carrier::kFastTcp: return yarp_number(kFastTcpNumber);
    case Carrier::kText: return Bytes{'C', 'O', 'N', 'N', 'E', 'C', 'T', ' '};
    case Carrier::kTextAck: return Bytes{'C', 'O', 'N', 'N', 'A', 'C', 'K', ' '};
    case Carrier::kNameServer: return Bytes{'N', 'A', 'M', 'E', '_', 'S', 'E', 'R'};
  }
  return {};
}

Bytes encode_connection_header(Carrier c, const std::string& sender) {
  Bytes out = carrier_magic(c);
  if (c == Carrier::kTcp || c == Carrier::kFastTcp) {
    put_i32(out, static_cast<std::int32_t>(sender.size() + 1));
    put_text(out, sender);
    put_u8(out, 0);
  } else if (carrier_is_text(c)) {
    put_text(out, sender);
    put_text(out, "\r\n");
  }
  return out;
}

ConnectionHeader decode_connection_header(ByteSource& src, const DecodeLimits& limits) {
  std::uint8_t m[8];
  src.read(m, 8);
  ConnectionHeader h;
  std::string name;
  if (is_yarp_number(m)) {
    const std::int32_t n = get_i32(m + 2);
    if (n == kTcpNumber) h.carrier = Carrier::kTcp;
    else if (n == kFastTcpNumber) h.carrier = Carrier::kFastTcp;
    else throw WireError("unsupported carrier YA<" + std::to_string(n) + ">RP (udp, mcast and shmem are not implemented)");
    const std::int32_t len = src.read_i32();
    if (len <= 0 || static_cast<std::size_t>(len) > limits.max_name_bytes) {
      throw WireError("sender name length " + std::to_string(len) + " out of range 1.." +
                      std::to_string(limits.max_name_bytes));
    }
    name = src.read_string(static_cast<std::size_t>(len));
    if (name.back() != '\0') throw WireError("sender name is not NUL-terminated");
    name.pop_back();
  } else if (std::memcmp(m, "CONNECT ", 8) == 0 || std::memcmp(m, "CONNACK ", 8) == 0) {
    h.carrier = m[4] == 'E' ? Carrier::kText : Carrier::kTextAck;
    name = src.read_line(limits.max_name_bytes);
  } else if (std::memcmp(m, "NAME_SER", 8) == 0) {
    h.carrier = Carrier::kNameServer;
    return h;
  } else {
    throw WireError("unknown carrier magic " + hex_bytes(m, 8));
  }
  if (name.find('\0') != std::string::npos) throw WireError("sender name contains a NUL byte");
  const auto space = name.find(' ');
  if (space != std::string::npos) {
    h.modifiers = name.substr(space + 1);
    name.resize(space);
  }
  h.sender = name;
  return h;
}

Bytes encode_header_reply(Carrier c, int local_port, const std::string& sender) {
  if (carrier_is_text(c)) {
    Bytes out;
    put_text(out, "Welcome " + sender + "\r\n");
    return out;
  }
  return yarp_number(local_port);
}

int decode_header_reply(ByteSource& src) {
  std::uint8_t b[8];
  src.read(b, 8);
  if (!is_yarp_number(b)) throw WireError("bad header reply " + hex_bytes(b, 8));
  return get_i32(b + 2);
}

Bytes encode_ack() { return yarp_number(0); }

void decode_ack(ByteSource& src) {
  std::uint8_t b[8];
  src.read(b, 8);
  if (!is_yarp_number(b)) throw WireError("expected an ack YA<0>RP, got " + hex_bytes(b, 8));
  const std::int32_t extra = get_i32(b + 2);
  if (extra < 0 || extra > 1024) throw WireError("ack with " + std::to_string(extra) + " extra bytes");
  std::uint8_t skip[1024];
  src.read(skip, static_cast<std::size_t>(extra));
}

}  // namespace periskin::yarp
