// libFuzzer target: everything a port decodes from a connection, in order: the carrier
// header, then framed messages (index, PortCommand, Bottle) or text lines, or a
// name-server command, and the client side's header reply and ack.
#include <cstddef>
#include <cstdint>

#include "plugins/yarp/wire/bottle_text.h"
#include "plugins/yarp/wire/carrier.h"
#include "plugins/yarp/wire/message.h"
#include "plugins/yarp/wire/name_protocol.h"
#include "plugins/yarp/wire/wire_error.h"

using namespace periskin::yarp;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  DecodeLimits limits;
  limits.max_message_bytes = 1 << 20;
  try {
    BufferSource src(data, size);
    const ConnectionHeader h = decode_connection_header(src, limits);
    if (h.carrier == Carrier::kNameServer) {
      (void)read_name_command(src, limits);
    } else if (carrier_is_text(h.carrier)) {
      for (int i = 0; i < 64 && src.remaining() > 0; ++i) {
        const std::string line = src.read_line(limits.max_line_bytes);
        if (line.empty()) continue;
        const PortCommand cmd = parse_text_command(line);
        if (cmd.is_data() || cmd.ch == 'a') (void)parse_text(src.read_line(limits.max_line_bytes), WireVersion::kYarp3, limits);
      }
    } else {
      for (int i = 0; i < 64 && src.remaining() > 0; ++i) {
        const Bytes payload = read_framed_payload(src, limits);
        for (WireVersion v : {WireVersion::kYarp3, WireVersion::kYarp4}) {
          try {
            const Payload p = decode_payload(payload, v, limits);
            (void)p.command.stamp();
          } catch (const WireError&) {
          }
        }
      }
    }
  } catch (const WireError&) {
  }
  // The connecting side's view: header reply, then acks.
  try {
    BufferSource src(data, size);
    (void)decode_header_reply(src);
    while (src.remaining() > 0) decode_ack(src);
  } catch (const WireError&) {
  }
  // Name-server replies.
  try {
    BufferSource src(data, size);
    for (const auto& line : read_name_reply(src, limits)) (void)parse_registration(line);
  } catch (const WireError&) {
  }
  return 0;
}
