// InputPort: receives Bottles (and Vectors, which decode as float64 Bottles) from any
// number of writers. Messages go to a callback (on the connection's thread) and/or to a
// bounded queue read with read() (non-blocking) or read_wait(). It can also subscribe
// to a remote output port itself, by a reverse connection (no listening needed).
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>

#include "plugins/yarp/wire/port_core.h"

namespace periskin::yarp {

struct Message {
  Bottle bottle;
  std::optional<Stamp> stamp;
  std::string sender;
};

class InputPort : public PortCore {
 public:
  using Callback = std::function<void(const Message&)>;

  explicit InputPort(std::string name, PortOptions options = {});
  ~InputPort() override;

  /// Called for every message, on the connection's thread, before it is queued. Set it
  /// before open(). With keep_queue false, messages are not queued.
  void set_callback(Callback callback, bool keep_queue = false);

  /// The oldest queued message, or nullopt when none is waiting.
  std::optional<Message> read();
  /// Waits up to timeout_ms for a message.
  std::optional<Message> read_wait(int timeout_ms);
  std::size_t pending() const;
  /// Messages received, and dropped because the queue was full.
  std::size_t received() const { return received_; }
  std::size_t dropped() const { return dropped_; }

  /// Subscribes to a remote output port: connects to it, sends our name, then the 'r'
  /// command; from then on it pushes its messages to us. Throws core::Error on failure.
  void connect_from(const std::string& source, Carrier carrier = Carrier::kTcp);
  void connect_from(const Contact& source, Carrier carrier = Carrier::kTcp);

 protected:
  std::optional<Bottle> on_data(const Bottle& data, const std::optional<Stamp>& stamp,
                                const std::string& sender, bool wants_reply) override;
  void on_close() override;

 private:
  Callback callback_;
  bool keep_queue_ = true;
  mutable std::mutex mutex_;
  std::condition_variable arrived_;
  std::deque<Message> queue_;
  std::atomic<std::size_t> received_{0};
  std::atomic<std::size_t> dropped_{0};
};

}  // namespace periskin::yarp
