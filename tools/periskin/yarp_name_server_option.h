// The `--nameserver HOST:PORT` option of the `periskin yarp-*` client commands (yarp-read,
// yarp-rpc): where the YARP name server (yarpserver or `periskin yarp-nameserver`) is.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "engine/core/error.h"
#include "plugins/yarp/wire/port_options.h"

namespace periskin::cli {

/// "HOST:PORT" (or ":PORT", or "PORT": host 127.0.0.1) as a name-server address; a located
/// core::InputError naming the option otherwise.
inline yarp::NameServerAddress parse_name_server_option(const std::string& text) {
  yarp::NameServerAddress a;
  const auto colon = text.rfind(':');
  const std::string host = colon == std::string::npos ? "" : text.substr(0, colon);
  const std::string port = colon == std::string::npos ? text : text.substr(colon + 1);
  std::size_t used = 0;
  int p = 0;
  try {
    p = std::stoi(port, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != port.size() || p < 1 || p > 65535) {
    throw core::InputError("--nameserver: expected HOST:PORT with a port in 1..65535, got '" + text + "'");
  }
  if (!host.empty()) a.host = host;
  a.port = p;
  return a;
}

/// Adds --nameserver to a command; the value lands in *text (default 127.0.0.1:10000).
inline void add_name_server_option(CLI::App& app, std::string* text) {
  app.add_option("--nameserver", *text, "the YARP name server, HOST:PORT (yarpserver or periskin yarp-nameserver)")
      ->capture_default_str();
}

}  // namespace periskin::cli
