// Message framing and payload composition (message.h).
#include "plugins/yarp/wire/message.h"

#include <algorithm>

#include "engine/core/error.h"
#include "plugins/yarp/wire/bottle_codec.h"
#include "plugins/yarp/wire/wire_error.h"

namespace periskin::yarp {

Bytes frame_message(const std::vector<Bytes>& blocks) {
  if (blocks.empty() || blocks.size() > 255) {
    throw core::InputError("yarp: a message has 1..255 blocks, not " + std::to_string(blocks.size()));
  }
  std::size_t total = 0;
  for (const auto& b : blocks) total += b.size();
  Bytes out;
  out.reserve(8 + 10 + 4 * blocks.size() + 4 + total);
  put_text(out, "YA");
  put_i32(out, 10);
  put_text(out, "RP");
  put_u8(out, static_cast<std::uint8_t>(blocks.size()));
  put_u8(out, 1);
  for (int i = 0; i < 8; ++i) put_u8(out, 0xff);
  for (const auto& b : blocks) put_i32(out, static_cast<std::int32_t>(b.size()));
  put_i32(out, 0);  // reply-block length
  for (const auto& b : blocks) put_bytes(out, b.data(), b.size());
  return out;
}

Bytes read_framed_payload(ByteSource& src, const DecodeLimits& limits) {
  std::uint8_t h[18];
  src.read(h, 18);
  if (h[0] != 'Y' || h[1] != 'A' || h[6] != 'R' || h[7] != 'P' || get_i32(h + 2) != 10) {
    throw WireError("expected a message index YA<10>RP, got " + hex_bytes(h, 8));
  }
  const std::size_t blocks = h[8];
  const std::size_t replies = h[9];
  if (blocks == 0) throw WireError("message index with no payload blocks");
  std::size_t total = 0;
  for (std::size_t i = 0; i < blocks + replies; ++i) {
    const std::int32_t len = src.read_i32();
    if (len < 0) throw WireError("negative block length in message index");
    total += static_cast<std::size_t>(len);
    if (total > limits.max_message_bytes) {
      throw WireError("message of more than " + std::to_string(limits.max_message_bytes) +
                      " bytes (the limit)");
    }
  }
  // Grow with the bytes that actually arrive, so an announced size costs nothing.
  Bytes payload;
  constexpr std::size_t kChunk = 64 * 1024;
  while (payload.size() < total) {
    const std::size_t n = std::min(kChunk, total - payload.size());
    const std::size_t at = payload.size();
    payload.resize(at + n);
    src.read(payload.data() + at, n);
  }
  return payload;
}

Bytes encode_bottle_message(const Bottle& b, const std::optional<Stamp>& stamp, bool reply,
                            WireVersion version) {
  const PortCommand cmd = stamp ? PortCommand::data_with_stamp(reply, *stamp) : PortCommand::data(reply);
  return frame_message({encode_port_command(cmd), encode_bottle(b, version)});
}

Bytes encode_vector_message(const double* values, std::size_t n, const std::optional<Stamp>& stamp,
                            WireVersion version) {
  const PortCommand cmd = stamp ? PortCommand::data_with_stamp(false, *stamp) : PortCommand::data(false);
  Bytes body;
  append_vector(body, values, n, version);
  Bytes header(body.begin(), body.begin() + 8);
  Bytes doubles(body.begin() + 8, body.end());
  return frame_message({encode_port_command(cmd), header, doubles});
}

Bytes encode_command_message(const PortCommand& cmd) { return frame_message({encode_port_command(cmd)}); }

Bytes encode_admin_message(const Bottle& b, WireVersion version) {
  return frame_message({encode_port_command(PortCommand::admin()), encode_bottle(b, version)});
}

Payload decode_payload(const Bytes& payload, WireVersion version, const DecodeLimits& limits) {
  BufferSource src(payload);
  Payload p;
  p.command = decode_port_command(src, limits);
  const char ch = p.command.ch;
  if (ch == 'd' || ch == 'D' || ch == 'a') {
    p.bottle = decode_bottle(src.cursor(), src.remaining(), version, limits);
  } else if (src.remaining() != 0 && ch != 'r' && ch != 'q') {
    throw WireError("unexpected content after PortCommand '" + std::string(1, ch) + "'");
  }
  return p;
}

}  // namespace periskin::yarp
