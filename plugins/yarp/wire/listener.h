// Listener: a listening socket with an accept thread, and one thread per connection (the
// accepted ones and any the owner adopts), bounded in number. stop() wakes every thread
// (shutting its socket down) and joins them all.
#pragma once

#include <atomic>
#include <functional>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "plugins/yarp/wire/socket.h"

namespace periskin::yarp {

class Listener {
 public:
  /// Runs on a connection's own thread; returning closes the connection.
  using Handler = std::function<void(Socket&)>;

  /// what names the owner in log messages ("port /r", "name server").
  Listener(std::string what, std::size_t max_connections);
  ~Listener();
  Listener(const Listener&) = delete;
  Listener& operator=(const Listener&) = delete;

  /// Binds host:port (0: ephemeral) and starts accepting; each connection runs handler.
  void start(const std::string& host, int port, Handler handler);
  /// Runs handler on a new tracked thread for a socket the owner opened. Returns false
  /// (and closes the socket) when stopped or at the connection limit.
  bool adopt(Socket socket, Handler handler);
  void stop();

  int port() const { return port_; }
  bool running() const { return running_; }
  std::size_t connection_count() const;

 private:
  struct Connection {
    Socket socket;
    std::thread thread;
    std::atomic<bool> done{false};
  };

  void accept_loop();
  bool launch(Socket socket, Handler handler);
  void reap_locked();

  std::string what_;
  std::size_t max_connections_;
  Socket listen_socket_;
  Handler handler_;
  std::thread accept_thread_;
  std::atomic<bool> running_{false};
  int port_ = 0;
  mutable std::mutex mutex_;
  std::list<std::unique_ptr<Connection>> connections_;
};

}  // namespace periskin::yarp
