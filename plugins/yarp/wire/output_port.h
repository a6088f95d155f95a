// OutputPort: streams Bottles and Vectors, with Stamp envelopes, to every connected
// reader. write() never blocks: each connection has its own sender thread and a bounded
// queue (PortOptions::max_queue; when full the oldest message is dropped), and a peer
// that stops acknowledging is dropped after io_timeout_ms. Connections are made by
// connect(), by `yarp connect` (admin [add]), or by a reader's reverse request (r).
#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <vector>

#include "plugins/yarp/wire/port_core.h"

namespace periskin::yarp {

struct OutputStats {
  std::size_t written = 0;  ///< write() calls
  std::size_t queued = 0;   ///< messages handed to connections
  std::size_t sent = 0;     ///< messages fully sent (and acknowledged on tcp)
  std::size_t dropped = 0;  ///< messages dropped because a connection was busy
  std::size_t connections = 0;
};

class OutputPort : public PortCore {
 public:
  explicit OutputPort(std::string name, PortOptions options = {});
  ~OutputPort() override;

  /// Opens a connection to a named input port (looked up on the name server).
  /// Throws core::Error when the port is unknown or unreachable.
  void connect(const std::string& target, Carrier carrier = Carrier::kTcp);
  /// Opens a connection to a port at a known address (no name server needed). A second
  /// connection to the same port name is not made.
  void connect(const Contact& target, Carrier carrier = Carrier::kTcp);
  /// Closes the connection(s) to target (sending "q"); returns whether one existed.
  bool disconnect(const std::string& target);
  /// Names of the connected readers.
  std::vector<std::string> connections() const;
  /// Blocks until at least n connections are established, or timeout; returns success.
  bool wait_for_connections(std::size_t n, int timeout_ms) const;

  /// Queues b for every connection; returns how many connections took it.
  std::size_t write(const Bottle& b, const std::optional<Stamp>& stamp = std::nullopt);
  /// A yarp::sig::Vector of doubles (3 blocks, as YARP sends it). n must be > 0.
  std::size_t write_vector(const double* values, std::size_t n,
                           const std::optional<Stamp>& stamp = std::nullopt);
  std::size_t write_vector(const std::vector<double>& v, const std::optional<Stamp>& stamp = std::nullopt) {
    return write_vector(v.data(), v.size(), stamp);
  }
  /// Queues an already framed message (index + payload).
  std::size_t write_framed(std::shared_ptr<const Bytes> message);

  OutputStats stats() const;
  /// Blocks until every queue is empty and nothing is in flight, or timeout.
  bool flush(int timeout_ms) const;

 protected:
  std::optional<Bottle> on_admin(const Bottle& command, const std::string& sender) override;
  bool on_reverse(Socket& socket, const ConnectionHeader& header) override;
  void on_close() override;

 private:
  struct Connection;
  void run_connection(const std::shared_ptr<Connection>& c, Socket& socket, bool handshake);
  std::shared_ptr<Connection> add_connection(const std::string& target, Carrier carrier);
  void remove_connection(const std::shared_ptr<Connection>& c);

  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::vector<std::shared_ptr<Connection>> connections_;
  std::atomic<std::size_t> written_{0};
  std::atomic<std::size_t> queued_{0};
  std::atomic<std::size_t> sent_{0};
  std::atomic<std::size_t> dropped_{0};
};

}  // namespace periskin::yarp
