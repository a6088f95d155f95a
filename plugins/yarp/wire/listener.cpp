// Listener: accept thread and per-connection threads (listener.h).
#include "plugins/yarp/wire/listener.h"

#include "engine/core/log.h"

namespace periskin::yarp {

Listener::Listener(std::string what, std::size_t max_connections)
    : what_(std::move(what)), max_connections_(max_connections) {}

Listener::~Listener() { stop(); }

void Listener::start(const std::string& host, int port, Handler handler) {
  listen_socket_ = Socket::listen(host, port);
  port_ = listen_socket_.local_port();
  handler_ = std::move(handler);
  running_ = true;
  accept_thread_ = std::thread([this] { accept_loop(); });
}

void Listener::accept_loop() {
  while (running_) {
    std::optional<Socket> s = listen_socket_.accept(200);
    if (!s) continue;
    if (!launch(std::move(*s), handler_)) {
      core::log().warn("yarp: {}: refusing a connection (limit of {} connections)", what_,
                       max_connections_);
    }
  }
}

bool Listener::adopt(Socket socket, Handler handler) { return launch(std::move(socket), std::move(handler)); }

bool Listener::launch(Socket socket, Handler handler) {
  std::lock_guard<std::mutex> lock(mutex_);
  reap_locked();
  if (!running_ || connections_.size() >= max_connections_) return false;
  auto conn = std::make_unique<Connection>();
  conn->socket = std::move(socket);
  Connection* c = conn.get();
  connections_.push_back(std::move(conn));
  c->thread = std::thread([this, c, handler = std::move(handler)] {
    try {
      handler(c->socket);
    } catch (const std::exception& e) {
      core::log().warn("yarp: {}: connection closed: {}", what_, e.what());
    }
    c->socket.shutdown();
    c->done = true;
  });
  return true;
}

void Listener::reap_locked() {
  for (auto it = connections_.begin(); it != connections_.end();) {
    if ((*it)->done) {
      (*it)->thread.join();
      it = connections_.erase(it);
    } else {
      ++it;
    }
  }
}

std::size_t Listener::connection_count() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::size_t n = 0;
  for (const auto& c : connections_) n += c->done ? 0 : 1;
  return n;
}

void Listener::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!running_ && connections_.empty() && !accept_thread_.joinable()) return;
    running_ = false;
  }
  listen_socket_.shutdown();  // wakes the accept thread's poll at once (Linux)
  if (accept_thread_.joinable()) accept_thread_.join();
  listen_socket_.close();
  std::list<std::unique_ptr<Connection>> conns;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto& c : connections_) c->socket.shutdown();
    conns.swap(connections_);
  }
  for (auto& c : conns) {
    if (c->thread.joinable()) c->thread.join();
  }
}

}  // namespace periskin::yarp
