// POSIX TCP sockets (socket.h).
#include "plugins/yarp/wire/socket.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>

#include "engine/core/error.h"
#include "plugins/yarp/wire/wire_error.h"

namespace periskin::yarp {

namespace {

std::string errno_text() { return std::strerror(errno); }

sockaddr_in resolve(const std::string& host, int port) {
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  if (host.empty() || host == "0.0.0.0") {
    addr.sin_addr.s_addr = htonl(INADDR_ANY);
    return addr;
  }
  if (inet_pton(AF_INET, host.c_str(), &addr.sin_addr) == 1) return addr;
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* res = nullptr;
  if (getaddrinfo(host.c_str(), nullptr, &hints, &res) != 0 || !res) {
    throw core::Error("yarp: cannot resolve host '" + host + "'");
  }
  addr.sin_addr = reinterpret_cast<sockaddr_in*>(res->ai_addr)->sin_addr;
  freeaddrinfo(res);
  return addr;
}

// poll() one fd for events, retrying on EINTR; returns revents or 0 on timeout.
short wait_for(int fd, short events, int timeout_ms) {
  pollfd p{fd, events, 0};
  for (;;) {
    const int r = ::poll(&p, 1, timeout_ms);
    if (r > 0) return p.revents;
    if (r == 0) return 0;
    if (errno != EINTR) throw ConnectionClosed("poll failed: " + errno_text());
  }
}

}  // namespace

Socket& Socket::operator=(Socket&& o) noexcept {
  if (this != &o) {
    close();
    fd_ = o.fd_;
    o.fd_ = -1;
  }
  return *this;
}

Socket Socket::connect(const std::string& host, int port, int timeout_ms) {
  const sockaddr_in addr = resolve(host, port);
  Socket s(::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0));
  if (!s.valid()) throw core::Error("yarp: socket() failed: " + errno_text());
  const int r = ::connect(s.fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof addr);
  if (r != 0 && errno != EINPROGRESS) {
    throw core::Error("yarp: cannot connect to " + host + ":" + std::to_string(port) + ": " + errno_text());
  }
  if (r != 0) {
    if (wait_for(s.fd_, POLLOUT, timeout_ms) == 0) {
      throw core::Error("yarp: timed out connecting to " + host + ":" + std::to_string(port));
    }
    int err = 0;
    socklen_t len = sizeof err;
    ::getsockopt(s.fd_, SOL_SOCKET, SO_ERROR, &err, &len);
    if (err != 0) {
      throw core::Error("yarp: cannot connect to " + host + ":" + std::to_string(port) + ": " +
                        std::strerror(err));
    }
  }
  const int one = 1;
  ::setsockopt(s.fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  return s;
}

Socket Socket::listen(const std::string& host, int port, int backlog) {
  const sockaddr_in addr = resolve(host, port);
  Socket s(::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0));
  if (!s.valid()) throw core::Error("yarp: socket() failed: " + errno_text());
  const int one = 1;
  ::setsockopt(s.fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  if (::bind(s.fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    throw core::Error("yarp: cannot listen on " + host + ":" + std::to_string(port) + ": " + errno_text());
  }
  if (::listen(s.fd_, backlog) != 0) throw core::Error("yarp: listen() failed: " + errno_text());
  return s;
}

int Socket::local_port() const {
  sockaddr_in addr{};
  socklen_t len = sizeof addr;
  if (::getsockname(fd_, reinterpret_cast<sockaddr*>(&addr), &len) != 0) return 0;
  return ntohs(addr.sin_port);
}

std::optional<Socket> Socket::accept(int timeout_ms) {
  if (wait_for(fd_, POLLIN, timeout_ms) == 0) return std::nullopt;
  const int fd = ::accept4(fd_, nullptr, nullptr, SOCK_CLOEXEC | SOCK_NONBLOCK);
  if (fd < 0) return std::nullopt;  // EAGAIN, ECONNABORTED, EMFILE: try again later
  const int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  return Socket(fd);
}

void Socket::send_all(const void* data, std::size_t n, int timeout_ms) {
  const auto* p = static_cast<const std::uint8_t*>(data);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (n > 0) {
    const ssize_t r = ::send(fd_, p, n, MSG_NOSIGNAL);
    if (r > 0) {
      p += r;
      n -= static_cast<std::size_t>(r);
      continue;
    }
    if (r < 0 && errno == EINTR) continue;
    if (r < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                            deadline - std::chrono::steady_clock::now()).count();
      if (left <= 0 || wait_for(fd_, POLLOUT, static_cast<int>(left)) == 0) {
        throw WireTimeout("send timed out after " + std::to_string(timeout_ms) + " ms");
      }
      continue;
    }
    throw ConnectionClosed("send failed: " + errno_text());
  }
}

std::size_t Socket::recv_some(void* dst, std::size_t n, int timeout_ms) {
  for (;;) {
    const ssize_t r = ::recv(fd_, dst, n, 0);
    if (r >= 0) return static_cast<std::size_t>(r);
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) {
      if (wait_for(fd_, POLLIN, timeout_ms) == 0) {
        throw WireTimeout("no data for " + std::to_string(timeout_ms) + " ms");
      }
      continue;
    }
    if (errno == ECONNRESET) return 0;
    throw ConnectionClosed("recv failed: " + errno_text());
  }
}

bool Socket::wait_readable(int timeout_ms) {
  return wait_for(fd_, POLLIN, timeout_ms) != 0;
}

std::string Socket::peer_ip() const {
  sockaddr_in addr{};
  socklen_t len = sizeof addr;
  if (::getpeername(fd_, reinterpret_cast<sockaddr*>(&addr), &len) != 0) return "";
  char buf[INET_ADDRSTRLEN] = {0};
  if (!::inet_ntop(AF_INET, &addr.sin_addr, buf, sizeof buf)) return "";
  return buf;
}

void Socket::shutdown_write() {
  if (fd_ >= 0) ::shutdown(fd_, SHUT_WR);
}

void Socket::shutdown() {
  if (fd_ >= 0) ::shutdown(fd_, SHUT_RDWR);
}

void Socket::close() {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

void SocketSource::read(std::uint8_t* dst, std::size_t n) {
  while (n > 0) {
    if (begin_ == end_) {
      // Large reads go straight to the destination.
      if (n >= sizeof buf_ || !buffered_) {
        const std::size_t got = socket_.recv_some(dst, n, timeout_ms_);
        if (got == 0) throw ConnectionClosed("connection closed by peer");
        dst += got;
        n -= got;
        continue;
      }
      begin_ = 0;
      end_ = socket_.recv_some(buf_, sizeof buf_, timeout_ms_);
      if (end_ == 0) throw ConnectionClosed("connection closed by peer");
    }
    const std::size_t take = std::min(n, end_ - begin_);
    std::memcpy(dst, buf_ + begin_, take);
    begin_ += take;
    dst += take;
    n -= take;
  }
}

}  // namespace periskin::yarp
