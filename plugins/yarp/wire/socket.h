// Socket: a small RAII wrapper over a POSIX TCP socket (IPv4), with deadlines on every
// blocking call, and SocketSource, a buffered ByteSource reading from one.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "plugins/yarp/wire/byte_io.h"

namespace periskin::yarp {

class Socket {
 public:
  Socket() = default;
  explicit Socket(int fd) : fd_(fd) {}
  Socket(Socket&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
  Socket& operator=(Socket&& o) noexcept;
  Socket(const Socket&) = delete;
  Socket& operator=(const Socket&) = delete;
  ~Socket() { close(); }

  /// Connects to host:port (a dotted IPv4 address or a host name), within timeout_ms.
  /// Throws core::Error when the connection cannot be made.
  static Socket connect(const std::string& host, int port, int timeout_ms = 3000);
  /// Binds and listens on host:port (port 0: an ephemeral port).
  static Socket listen(const std::string& host, int port, int backlog = 16);

  bool valid() const { return fd_ >= 0; }
  int fd() const { return fd_; }
  /// The local TCP port (after listen or connect).
  int local_port() const;

  /// Waits up to timeout_ms for a connection; nullopt on timeout.
  std::optional<Socket> accept(int timeout_ms);
  /// Sends all n bytes; throws ConnectionClosed / WireTimeout.
  void send_all(const void* data, std::size_t n, int timeout_ms);
  void send_all(const Bytes& b, int timeout_ms) { send_all(b.data(), b.size(), timeout_ms); }
  /// Receives 1..n bytes; 0 at end of stream. Throws WireTimeout after timeout_ms
  /// (negative: wait forever).
  std::size_t recv_some(void* dst, std::size_t n, int timeout_ms);
  /// Waits up to timeout_ms (negative: forever) until bytes or end of stream can be read.
  bool wait_readable(int timeout_ms);
  /// The peer's IPv4 address, or "" when unknown.
  std::string peer_ip() const;
  /// Half-closes: no more sends (the peer reads end of stream), receiving still works.
  void shutdown_write();
  /// Wakes any thread blocked on this socket (shutdown both directions).
  void shutdown();
  void close();

 private:
  int fd_ = -1;
};

/// A ByteSource over a socket. Each read waits at most timeout_ms for more bytes.
/// Buffered by default; an unbuffered one never reads past what was asked for (for a
/// handshake after which another reader takes the socket over).
class SocketSource : public ByteSource {
 public:
  SocketSource(Socket& socket, int timeout_ms, bool buffered = true)
      : socket_(socket), timeout_ms_(timeout_ms), buffered_(buffered) {}
  void read(std::uint8_t* dst, std::size_t n) override;
  void set_timeout(int timeout_ms) { timeout_ms_ = timeout_ms; }
  /// Whether bytes are already buffered.
  bool has_buffered() const { return begin_ < end_; }

 private:
  Socket& socket_;
  int timeout_ms_;
  bool buffered_;
  std::uint8_t buf_[16384];
  std::size_t begin_ = 0;
  std::size_t end_ = 0;
};

}  // namespace periskin::yarp
