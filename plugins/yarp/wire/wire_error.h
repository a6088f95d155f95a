// WireError: the exception every decoder in periskin::yarp throws on malformed or
// over-limit bytes from the network. It is a core::InputError (bad input, exit code 2).
#pragma once

#include <string>

#include "engine/core/error.h"

namespace periskin::yarp {

/// Malformed, truncated or over-limit network input; the message says what and where.
class WireError : public core::InputError {
 public:
  explicit WireError(const std::string& message) : core::InputError("yarp: " + message) {}
};

/// The peer closed the connection (FIN/RST) before a complete unit was read.
class ConnectionClosed : public WireError {
 public:
  explicit ConnectionClosed(const std::string& message) : WireError(message) {}
};

/// A blocking read or write ran past its deadline.
class WireTimeout : public WireError {
 public:
  explicit WireTimeout(const std::string& message) : WireError(message) {}
};

}  // namespace periskin::yarp
