// Message framing on the tcp carriers (PROTOCOL.md §5): the index (YA<10>RP, block count,
// block lengths) followed by the payload, and the payloads ports send: PortCommand then
// a Bottle or a Vector, with or without a Stamp envelope.
#pragma once

#include <optional>
#include <vector>

#include "plugins/yarp/wire/bottle.h"
#include "plugins/yarp/wire/byte_io.h"
#include "plugins/yarp/wire/limits.h"
#include "plugins/yarp/wire/port_command.h"
#include "plugins/yarp/wire/stamp.h"
#include "plugins/yarp/wire/wire_version.h"

namespace periskin::yarp {

/// Index plus the blocks, as one buffer. At most 255 blocks.
Bytes frame_message(const std::vector<Bytes>& blocks);

/// Reads one framed message (index then payload) and returns the payload, all blocks
/// joined. Throws WireError on a bad index or a payload over limits.max_message_bytes.
Bytes read_framed_payload(ByteSource& src, const DecodeLimits& limits = {});

/// A data message as YARP sends it: 2 blocks, PortCommand (~D, ~d, or the Stamp form)
/// and the Bottle.
Bytes encode_bottle_message(const Bottle& b, const std::optional<Stamp>& stamp = std::nullopt,
                            bool reply = false, WireVersion version = WireVersion::kYarp3);
/// A yarp::sig::Vector message: 3 blocks, PortCommand, Vector header (tag, n), doubles.
Bytes encode_vector_message(const double* values, std::size_t n,
                            const std::optional<Stamp>& stamp = std::nullopt,
                            WireVersion version = WireVersion::kYarp3);
/// A message of one block holding only a PortCommand ("q", "~r").
Bytes encode_command_message(const PortCommand& cmd);
/// An admin message: ~a then the Bottle (what `yarp admin rpc` sends).
Bytes encode_admin_message(const Bottle& b, WireVersion version = WireVersion::kYarp3);

/// A decoded payload: the PortCommand and, for data and admin commands, the Bottle.
struct Payload {
  PortCommand command;
  std::optional<Bottle> bottle;
};

/// Splits a payload into PortCommand and content; the content of a data or admin
/// command is decoded as one Bottle (nothing may follow it).
Payload decode_payload(const Bytes& payload, WireVersion version = WireVersion::kYarp3,
                       const DecodeLimits& limits = {});

}  // namespace periskin::yarp
