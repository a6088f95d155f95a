// Little-endian byte writing (append to a Bytes buffer) and bounded reading from a
// ByteSource: a memory buffer here, a socket in socket.h. Every integer on the YARP wire
// is little-endian; these helpers convert explicitly, never by copying structs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace periskin::yarp {

using Bytes = std::vector<std::uint8_t>;

// --- writing ---
void put_u8(Bytes& out, std::uint8_t v);
void put_i16(Bytes& out, std::int16_t v);
void put_i32(Bytes& out, std::int32_t v);
void put_i64(Bytes& out, std::int64_t v);
void put_f32(Bytes& out, float v);
void put_f64(Bytes& out, double v);
void put_bytes(Bytes& out, const void* data, std::size_t n);
void put_text(Bytes& out, std::string_view text);

// --- reading ---
std::int32_t get_i32(const std::uint8_t* p);
std::int64_t get_i64(const std::uint8_t* p);

/// A stream of bytes to decode. read() delivers exactly n bytes or throws
/// (ConnectionClosed at end of input, WireTimeout, WireError).
class ByteSource {
 public:
  virtual ~ByteSource() = default;
  virtual void read(std::uint8_t* dst, std::size_t n) = 0;
  /// Bytes known to remain, or SIZE_MAX when unknown (a socket).
  virtual std::size_t remaining() const { return static_cast<std::size_t>(-1); }

  std::uint8_t read_u8();
  std::int16_t read_i16();
  std::int32_t read_i32();
  std::int64_t read_i64();
  float read_f32();
  double read_f64();
  std::string read_string(std::size_t n);
  /// Reads up to and including '\n'; returns the line without "\r\n"/"\n".
  std::string read_line(std::size_t max_bytes);
};

/// A ByteSource over memory that it does not own.
class BufferSource : public ByteSource {
 public:
  BufferSource(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  explicit BufferSource(const Bytes& bytes) : BufferSource(bytes.data(), bytes.size()) {}
  BufferSource(Bytes&&) = delete;  // it would read a destroyed temporary
  void read(std::uint8_t* dst, std::size_t n) override;
  std::size_t remaining() const override { return size_ - pos_; }
  std::size_t position() const { return pos_; }
  const std::uint8_t* cursor() const { return data_ + pos_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

/// Hex dump "59 41 0a ..." of the first max bytes, for error messages and tests.
std::string hex_bytes(const std::uint8_t* data, std::size_t n, std::size_t max = 32);

}  // namespace periskin::yarp

namespace periskin::yarp {

/// Wraps another ByteSource and refuses to deliver more than budget bytes in total
/// (WireError), so a stream decoder of unframed data (an RPC reply) stays bounded.
class BoundedSource : public ByteSource {
 public:
  BoundedSource(ByteSource& inner, std::size_t budget) : inner_(inner), budget_(budget) {}
  void read(std::uint8_t* dst, std::size_t n) override;
  std::size_t remaining() const override;
  std::size_t consumed() const { return used_; }

 private:
  ByteSource& inner_;
  std::size_t budget_;
  std::size_t used_ = 0;
};

}  // namespace periskin::yarp
