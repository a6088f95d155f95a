// libFuzzer target: the binary Bottle decoder, both wire versions. A decoded Bottle must
// re-encode to bytes that decode to the same Bottle, and print as text.
#include <cstddef>
#include <cstdint>

#include "plugins/yarp/wire/bottle_codec.h"
#include "plugins/yarp/wire/bottle_text.h"
#include "plugins/yarp/wire/wire_error.h"

using namespace periskin::yarp;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  DecodeLimits limits;
  limits.max_message_bytes = 1 << 20;
  for (WireVersion v : {WireVersion::kYarp3, WireVersion::kYarp4}) {
    try {
      const Bottle b = decode_bottle(data, size, v, limits);
      const Bytes again = encode_bottle(b, v);
      if (!(decode_bottle(again, v, limits) == b)) __builtin_trap();
      (void)format_text(b);
    } catch (const WireError&) {
      // Malformed input is expected; anything else (a crash, another exception) is a bug.
    }
  }
  return 0;
}
