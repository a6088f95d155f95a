// Little-endian helpers and the in-memory ByteSource (byte_io.h).
#include "plugins/yarp/wire/byte_io.h"

#include <cstring>

#include "plugins/yarp/wire/wire_error.h"

namespace periskin::yarp {

void put_u8(Bytes& out, std::uint8_t v) { out.push_back(v); }

void put_i16(Bytes& out, std::int16_t v) {
  const auto u = static_cast<std::uint16_t>(v);
  out.push_back(static_cast<std::uint8_t>(u & 0xff));
  out.push_back(static_cast<std::uint8_t>(u >> 8));
}

void put_i32(Bytes& out, std::int32_t v) {
  const auto u = static_cast<std::uint32_t>(v);
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(u >> (8 * i)));
}

void put_i64(Bytes& out, std::int64_t v) {
  const auto u = static_cast<std::uint64_t>(v);
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<std::uint8_t>(u >> (8 * i)));
}

void put_f32(Bytes& out, float v) {
  std::uint32_t u;
  std::memcpy(&u, &v, 4);
  put_i32(out, static_cast<std::int32_t>(u));
}

void put_f64(Bytes& out, double v) {
  std::uint64_t u;
  std::memcpy(&u, &v, 8);
  put_i64(out, static_cast<std::int64_t>(u));
}

void put_bytes(Bytes& out, const void* data, std::size_t n) {
  const auto* p = static_cast<const std::uint8_t*>(data);
  out.insert(out.end(), p, p + n);
}

void put_text(Bytes& out, std::string_view text) { put_bytes(out, text.data(), text.size()); }

std::int32_t get_i32(const std::uint8_t* p) {
  std::uint32_t u = 0;
  for (int i = 0; i < 4; ++i) u |= static_cast<std::uint32_t>(p[i]) << (8 * i);
  return static_cast<std::int32_t>(u);
}

std::int64_t get_i64(const std::uint8_t* p) {
  std::uint64_t u = 0;
  for (int i = 0; i < 8; ++i) u |= static_cast<std::uint64_t>(p[i]) << (8 * i);
  return static_cast<std::int64_t>(u);
}

std::uint8_t ByteSource::read_u8() {
  std::uint8_t b;
  read(&b, 1);
  return b;
}

std::int16_t ByteSource::read_i16() {
  std::uint8_t b[2];
  read(b, 2);
  return static_cast<std::int16_t>(static_cast<std::uint16_t>(b[0] | (b[1] << 8)));
}

std::int32_t ByteSource::read_i32() {
  std::uint8_t b[4];
  read(b, 4);
  return get_i32(b);
}

std::int64_t ByteSource::read_i64() {
  std::uint8_t b[8];
  read(b, 8);
  return get_i64(b);
}

float ByteSource::read_f32() {
  const auto u = static_cast<std::uint32_t>(read_i32());
  float v;
  std::memcpy(&v, &u, 4);
  return v;
}

double ByteSource::read_f64() {
  const auto u = static_cast<std::uint64_t>(read_i64());
  double v;
  std::memcpy(&v, &u, 8);
  return v;
}

std::string ByteSource::read_string(std::size_t n) {
  if (n > remaining()) {
    throw WireError("truncated input: " + std::to_string(n) + " bytes announced, " +
                    std::to_string(remaining()) + " left");
  }
  std::string s(n, '\0');
  if (n > 0) read(reinterpret_cast<std::uint8_t*>(s.data()), n);
  return s;
}

std::string ByteSource::read_line(std::size_t max_bytes) {
  std::string line;
  for (;;) {
    const char c = static_cast<char>(read_u8());
    if (c == '\n') break;
    if (line.size() >= max_bytes) {
      throw WireError("text line longer than " + std::to_string(max_bytes) + " bytes");
    }
    line.push_back(c);
  }
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return line;
}

void BufferSource::read(std::uint8_t* dst, std::size_t n) {
  if (n > size_ - pos_) {
    throw WireError("truncated input: wanted " + std::to_string(n) + " bytes at offset " +
                           std::to_string(pos_) + ", " + std::to_string(size_ - pos_) +
                           " left");
  }
  if (n > 0) std::memcpy(dst, data_ + pos_, n);
  pos_ += n;
}

std::string hex_bytes(const std::uint8_t* data, std::size_t n, std::size_t max) {
  static const char* digits = "0123456789abcdef";
  std::string s;
  for (std::size_t i = 0; i < n && i < max; ++i) {
    if (i) s.push_back(' ');
    s.push_back(digits[data[i] >> 4]);
    s.push_back(digits[data[i] & 15]);
  }
  if (n > max) s += " ...";
  return s;
}

}  // namespace periskin::yarp

namespace periskin::yarp {

void BoundedSource::read(std::uint8_t* dst, std::size_t n) {
  if (n > budget_ - used_) {
    throw WireError("message larger than the limit of " + std::to_string(budget_) + " bytes");
  }
  inner_.read(dst, n);
  used_ += n;
}

std::size_t BoundedSource::remaining() const {
  const std::size_t left = budget_ - used_;
  const std::size_t inner = inner_.remaining();
  return inner < left ? inner : left;
}

}  // namespace periskin::yarp
