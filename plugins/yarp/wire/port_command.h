// PortCommand (PROTOCOL.md §6): the 8-byte prefix of every message payload on the tcp
// carriers, `int32 len | '~' | ch | 0 | 1`, followed by a NUL-terminated string of len
// bytes when ch == 0. The command char is ch, or the string's first char; the rest of
// the string is an argument (a Stamp envelope after "D "/"d ").
#pragma once

#include <optional>
#include <string>

#include "plugins/yarp/wire/byte_io.h"
#include "plugins/yarp/wire/limits.h"
#include "plugins/yarp/wire/stamp.h"

namespace periskin::yarp {

struct PortCommand {
  char ch = 'D';         ///< the command char: d D a r q ...
  std::string argument;  ///< after the command char ("0 1797060668.45712" for an envelope)
  bool string_form = false;  ///< sent as ch = 0 + string (envelopes, "q", "a")

  /// 'd' data with a reply wanted, 'D' data without.
  bool is_data() const { return ch == 'd' || ch == 'D'; }
  bool wants_reply() const { return ch == 'd'; }
  /// The envelope of a data command, if its argument parses as one.
  std::optional<Stamp> stamp() const;

  static PortCommand data(bool reply);
  static PortCommand data_with_stamp(bool reply, const Stamp& s);
  static PortCommand admin();     ///< `~a`
  static PortCommand reverse();   ///< `~r`
  static PortCommand close();     ///< "q" (string form, as YARP sends it)
};

void append_port_command(Bytes& out, const PortCommand& cmd);
Bytes encode_port_command(const PortCommand& cmd);
/// Reads a PortCommand; throws WireError on a bad marker or an over-long string.
PortCommand decode_port_command(ByteSource& src, const DecodeLimits& limits = {});

/// A PortCommand line on the text carriers ("d", "D", "a", "q", ...).
PortCommand parse_text_command(const std::string& line);

}  // namespace periskin::yarp
