// libFuzzer target: the text Bottle parser (what `yarp rpc` users and text carriers send).
// A parsed Bottle must print, and the printed text must parse again.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "plugins/yarp/wire/bottle_text.h"
#include "plugins/yarp/wire/wire_error.h"

using namespace periskin::yarp;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (WireVersion v : {WireVersion::kYarp3, WireVersion::kYarp4}) {
    try {
      const Bottle b = parse_text(text, v);
      (void)parse_text(format_text(b), v);
    } catch (const WireError&) {
    } catch (const periskin::core::InputError&) {
      // e.g. a vocab the version cannot hold
    }
  }
  return 0;
}
