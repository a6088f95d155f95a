// Connection handshake (PROTOCOL.md §4): the 8-byte carrier magic, the sender name, and
// the receiver's header reply; plus the tcp acknowledgement (§5.3).
#pragma once

#include <string>

#include "plugins/yarp/wire/byte_io.h"
#include "plugins/yarp/wire/limits.h"

namespace periskin::yarp {

enum class Carrier {
  kTcp,        ///< YA<7908>RP, binary with acks (the YARP default)
  kFastTcp,    ///< YA<7780>RP, binary without acks
  kText,       ///< "CONNECT ", text lines without acks
  kTextAck,    ///< "CONNACK ", text lines with "<ACK>" (what admin tools use)
  kNameServer  ///< "NAME_SER": a legacy name-server text command follows
};

const char* to_string(Carrier c);
/// "tcp", "fast_tcp", "text", "text_ack"; throws core::InputError otherwise.
Carrier parse_carrier(const std::string& name);
/// Whether the receiver acknowledges every message on this carrier.
bool carrier_has_acks(Carrier c);
bool carrier_is_text(Carrier c);

/// The 8-byte magic of a carrier ("YA" int32 "RP", or ASCII).
Bytes carrier_magic(Carrier c);

/// What the connecting side sends first: magic and sender name (tcp: int32 length with the
/// NUL counted, name, NUL; text: name then "\r\n").
Bytes encode_connection_header(Carrier c, const std::string& sender);

struct ConnectionHeader {
  Carrier carrier = Carrier::kTcp;
  std::string sender;     ///< "/w", "anon_rpc", "admin"; empty for kNameServer
  std::string modifiers;  ///< anything after the first space of the sender (ignored)
  /// A rooted name ("/w") is a port; anything else is a tool.
  bool from_port() const { return !sender.empty() && sender[0] == '/'; }
};

/// Reads a connection header. For kNameServer only the 8 magic bytes are consumed.
/// Throws WireError for an unknown or unsupported carrier, or a bad sender name.
ConnectionHeader decode_connection_header(ByteSource& src, const DecodeLimits& limits = {});

/// The receiver's reply: YA<port>RP for tcp carriers, "Welcome <sender>\r\n" for text.
Bytes encode_header_reply(Carrier c, int local_port, const std::string& sender);
/// Reads the tcp header reply and returns its port value (which senders ignore).
int decode_header_reply(ByteSource& src);

/// The tcp acknowledgement YA<0>RP.
Bytes encode_ack();
/// Reads an ack (YA<n>RP plus n bytes, n bounded). Throws WireError otherwise.
void decode_ack(ByteSource& src);
/// Whether 8 bytes are exactly YA<0>RP.
bool is_ack(const std::uint8_t* b8);

/// Whether 8 bytes are "YA" int32 "RP".
bool is_yarp_number(const std::uint8_t* b8);

}  // namespace periskin::yarp
