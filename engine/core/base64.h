// Base64 (RFC 4648, standard alphabet, '=' padding) for binary payloads in JSON, such as
// image data in recorded bus messages.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace periskin::core {

std::string base64_encode(const std::uint8_t* data, std::size_t size);
inline std::string base64_encode(const std::vector<std::uint8_t>& data) {
  return base64_encode(data.data(), data.size());
}
/// Throws core::InputError for characters outside the alphabet or a bad length.
std::vector<std::uint8_t> base64_decode(std::string_view text);

}  // namespace periskin::core
