// The text Bottle format (PROTOCOL.md §10): what `yarp rpc` and `yarp read` type and
// print, and what the text/text_ack carriers send. `hello "a string" 42 3.14 (1 2) [ok]
// {1 2 255}`.
#pragma once

#include <string>
#include <string_view>

#include "plugins/yarp/wire/bottle.h"
#include "plugins/yarp/wire/limits.h"
#include "plugins/yarp/wire/wire_version.h"

namespace periskin::yarp {

/// Parses one text Bottle. Throws WireError on an unbalanced bracket, a bad escape or a
/// blob byte outside 0..255, and when nesting or length exceeds limits. The version
/// decides whether a vocab of 5..8 chars is a VOCAB64 (YARP 4) or an error (YARP 3).
Bottle parse_text(std::string_view text, WireVersion version = WireVersion::kYarp3,
                  const DecodeLimits& limits = {});

/// Prints a Bottle as YARP does: floats with full precision and always a '.', strings
/// bare when they are identifiers, otherwise quoted with C escapes.
std::string format_text(const Bottle& b);
std::string format_value(const Value& v);

}  // namespace periskin::yarp
