// WireVersion and the Bottle type tags of each YARP major version. YARP 4.0 renumbered
// the floating-point tags (PROTOCOL.md §7.1); there is no negotiation on the wire, so the
// version is a configuration setting of every codec and port.
#pragma once

#include <cstdint>

namespace periskin::yarp {

enum class WireVersion {
  kYarp3,  ///< YARP 2.x/3.x: FLOAT32 = 128, FLOAT64 = 10 (default)
  kYarp4,  ///< YARP 4.0: FLOAT32 = 10, FLOAT64 = 20, VOCAB64 = 18
};

// Tags that are the same in every version.
namespace tag {
constexpr std::int32_t kInt8 = 32;
constexpr std::int32_t kInt16 = 64;
constexpr std::int32_t kInt32 = 1;
constexpr std::int32_t kInt64 = 17;
constexpr std::int32_t kVocab32 = 9;
constexpr std::int32_t kString = 4;
constexpr std::int32_t kBlob = 12;
constexpr std::int32_t kList = 256;
constexpr std::int32_t kDict = 512;
}  // namespace tag

/// The version-dependent tags; 0 means "not in this version".
struct FloatTags {
  std::int32_t float32;
  std::int32_t float64;
  std::int32_t vocab64;
};

constexpr FloatTags float_tags(WireVersion v) {
  return v == WireVersion::kYarp4 ? FloatTags{10, 20, 18} : FloatTags{128, 10, 0};
}

const char* to_string(WireVersion v);
/// "3" / "yarp3" / "4" / "yarp4"; throws core::InputError otherwise.
WireVersion parse_wire_version(const char* text);

}  // namespace periskin::yarp
