// DecodeLimits: the bounds every decoder enforces on untrusted bytes.
#pragma once

#include <cstddef>

namespace periskin::yarp {

/// Limits applied while decoding network input. A violation throws WireError.
struct DecodeLimits {
  /// Largest message payload (sum of the index block lengths), and largest raw reply.
  std::size_t max_message_bytes = 16u << 20;  // 16 MiB (a 640x480 RGB image is 0.9 MiB)
  /// Largest element count of one list (a nested list counts separately). A decoded
  /// element takes about 64 bytes of memory: 512 Ki elements (a 640x480 depth Vector
  /// fits) cost at most 32 MiB.
  std::size_t max_list_length = 1u << 19;
  /// Deepest list nesting; the top-level Bottle is depth 1.
  std::size_t max_depth = 32;
  /// Longest string or blob.
  std::size_t max_string_bytes = 16u << 20;
  /// Longest sender name in a connection header (YARP caps it at 1000).
  std::size_t max_name_bytes = 1000;
  /// Longest text line (text carriers, name-server protocol).
  std::size_t max_line_bytes = 64u << 10;
};

}  // namespace periskin::yarp
