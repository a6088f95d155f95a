// Binary Bottle encoding and decoding (PROTOCOL.md §7): a list code 256|S, a count, then
// the elements, untagged when the list is specialized (all elements of one unit type).
#pragma once

#include "plugins/yarp/wire/bottle.h"
#include "plugins/yarp/wire/byte_io.h"
#include "plugins/yarp/wire/limits.h"
#include "plugins/yarp/wire/wire_version.h"

namespace periskin::yarp {

/// The wire tag of one value (a list's tag is 256 | its specialization).
std::int32_t value_tag(const Value& v, WireVersion version);

/// Appends the binary form of b. Throws core::InputError for a value the version cannot
/// carry (VOCAB64 in YARP 3).
void append_bottle(Bytes& out, const Bottle& b, WireVersion version = WireVersion::kYarp3);
Bytes encode_bottle(const Bottle& b, WireVersion version = WireVersion::kYarp3);

/// Appends a yarp::sig::Vector of doubles: exactly a float64 Bottle (tag 266 in YARP 3,
/// 276 in YARP 4). YARP's Vector reader rejects an empty Vector; so does this function.
void append_vector(Bytes& out, const double* values, std::size_t n,
                   WireVersion version = WireVersion::kYarp3);

/// Reads one Bottle from src (it may be a socket: nothing past the Bottle is consumed).
/// Throws WireError on malformed or over-limit input.
Bottle decode_bottle(ByteSource& src, WireVersion version = WireVersion::kYarp3,
                     const DecodeLimits& limits = {});
/// Decodes a buffer that must hold exactly one Bottle (trailing bytes are an error).
Bottle decode_bottle(const std::uint8_t* data, std::size_t size,
                     WireVersion version = WireVersion::kYarp3, const DecodeLimits& limits = {});
inline Bottle decode_bottle(const Bytes& bytes, WireVersion version = WireVersion::kYarp3,
                            const DecodeLimits& limits = {}) {
  return decode_bottle(bytes.data(), bytes.size(), version, limits);
}

}  // namespace periskin::yarp
