// PortCore: what every port shares. It listens (Listener), registers with the name
// server, performs the receiving side of the handshake on each connection, and serves
// the messages that arrive: data (d/D, with envelopes), admin commands (a: [ver], [list],
// [add], [del]), reverse requests (r) and close (q), over tcp, fast_tcp, text and
// text_ack. A malformed byte stream closes that connection with a logged reason.
// OutputPort, InputPort and RpcServer derive from it and override the hooks.
#pragma once

#include <atomic>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>

#include "plugins/yarp/wire/bottle.h"
#include "plugins/yarp/wire/carrier.h"
#include "plugins/yarp/wire/contact.h"
#include "plugins/yarp/wire/listener.h"
#include "plugins/yarp/wire/port_command.h"
#include "plugins/yarp/wire/port_options.h"
#include "plugins/yarp/wire/stamp.h"

namespace periskin::yarp {

class PortCore {
 public:
  PortCore(std::string name, PortOptions options);
  virtual ~PortCore();
  PortCore(const PortCore&) = delete;
  PortCore& operator=(const PortCore&) = delete;

  /// Listens, then registers with the name server (if configured). Throws core::Error.
  void open();
  /// Unregisters and closes every connection. Idempotent. Derived destructors call it.
  void close();

  const std::string& name() const { return name_; }
  const PortOptions& options() const { return options_; }
  /// The TCP port this port listens on (after open()).
  int port() const { return listener_.port(); }
  /// How others reach this port.
  Contact contact() const;
  bool is_open() const { return listener_.running(); }
  /// Connections closed because of malformed bytes or a protocol error.
  std::size_t protocol_errors() const { return protocol_errors_; }
  /// Names of the ports currently connected into this port.
  std::set<std::string> input_names() const;

 protected:
  /// Data arrived (d/D). Return the reply for a 'd' request, or nullopt for none.
  virtual std::optional<Bottle> on_data(const Bottle& data, const std::optional<Stamp>& stamp,
                                        const std::string& sender, bool wants_reply);
  /// An admin command the core does not answer itself ([add], [del], [list] [out]).
  virtual std::optional<Bottle> on_admin(const Bottle& command, const std::string& sender);
  /// A peer asked to reverse its connection (r). Return true after serving it as an
  /// output connection on this thread (the socket then belongs to the caller).
  virtual bool on_reverse(Socket& socket, const ConnectionHeader& header);
  /// Called by open() after listening, before registering.
  virtual void on_open() {}
  /// Called by close() before the listener stops (wake your own waiting threads here).
  virtual void on_close() {}

  /// Serves an established connection: the message loop after the header phase. Used
  /// for accepted connections and for connections we opened and reversed.
  void serve_messages(Socket& socket, SocketSource& src, const ConnectionHeader& header);

  /// The name client of options().name_server; throws core::Error when none is set.
  std::optional<Contact> lookup(const std::string& port_name) const;

  Listener listener_;

 private:
  void serve_connection(Socket& socket);
  std::optional<Bottle> dispatch(const PortCommand& cmd, const std::optional<Bottle>& bottle,
                                 Socket& socket, const ConnectionHeader& header, bool& stop);
  Bottle admin(const Bottle& command, const std::string& sender);

  std::string name_;
  PortOptions options_;
  bool registered_ = false;
  std::atomic<std::size_t> protocol_errors_{0};
  mutable std::mutex inputs_mutex_;
  std::multiset<std::string> inputs_;
};

}  // namespace periskin::yarp
