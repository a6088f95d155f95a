// `periskin yarp-rpc PORT [COMMAND...]`: like `yarp rpc`, sends text Bottles to a YARP RPC
// port and prints the replies. With COMMAND words the command is their text (joined by
// spaces, parsed as a text Bottle: `set behaviour reach`, `[set] [vel] 0 10.0`) and the
// reply is printed once; without, every line of stdin is one command and each reply is
// printed as `Response: <reply>` (what `yarp rpc` prints). `--json` prints replies as JSON
// (the layout of `periskin yarp-read --json`'s "bottle"). The port is looked up on the name
// server; the connection is tcp (the sender name `--name`, default /periskin/yarp-rpc/<pid>).
// Exit 0 when every command got a reply; 1 when the port cannot be reached or a command
// got none; 2 for a command that is not a valid text Bottle.
#include <iostream>

#include <nlohmann/json.hpp>
#include <unistd.h>

#include "engine/core/error.h"
#include "plugins/yarp/wire/bottle_text.h"
#include "plugins/yarp/wire/name_client.h"
#include "plugins/yarp/wire/rpc_client.h"
#include "tools/periskin/command.h"
#include "tools/periskin/yarp_bottle_json.h"
#include "tools/periskin/yarp_name_server_option.h"

namespace periskin::cli {

namespace {

struct YarpRpcOptions {
  std::string port;
  std::vector<std::string> command;
  std::string name;
  std::string nameserver = "127.0.0.1:10000";
  bool json = false;
  double timeout_s = 5;
  int wire_version = 3;
};

CommandAction setup_yarp_rpc(CLI::App& app) {
  auto o = std::make_shared<YarpRpcOptions>();
  app.add_option("port", o->port, "the RPC port, e.g. /icubSim/rpc:i")->required();
  app.add_option("command", o->command, "the command as text Bottle words; none: one command per stdin line");
  app.add_flag("--json", o->json, "print replies as JSON");
  app.add_option("--name", o->name, "our sender name (default /periskin/yarp-rpc/<pid>)");
  app.add_option("--timeout", o->timeout_s, "seconds to wait for the connection and for each reply")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--wire-version", o->wire_version, "the server's YARP major version (3 or 4: float tags differ)")
      ->capture_default_str()
      ->check(CLI::IsMember(std::vector<int>{3, 4}));
  add_name_server_option(app, &o->nameserver);
  return [o]() -> int {
    const yarp::NameServerAddress ns = parse_name_server_option(o->nameserver);
    const yarp::WireVersion version = o->wire_version == 4 ? yarp::WireVersion::kYarp4 : yarp::WireVersion::kYarp3;
    const int timeout_ms = static_cast<int>(o->timeout_s * 1000);
    // A command given as words must be a text Bottle before anything is connected.
    std::optional<yarp::Bottle> one;
    if (!o->command.empty()) {
      std::string text;
      for (const auto& w : o->command) text += (text.empty() ? "" : " ") + w;
      one = yarp::parse_text(text, version);
    }
    std::optional<yarp::Contact> server;
    try {
      server = yarp::NameClient(ns.host, ns.port, timeout_ms).query(o->port);
    } catch (const std::exception& e) {
      std::cerr << "periskin: error: yarp-rpc: no name server at " << ns.host << ":" << ns.port << " (" << e.what() << ")"
                << std::endl;
      return 1;
    }
    if (!server) {
      std::cerr << "periskin: error: yarp-rpc: port " << o->port << " is not registered on " << ns.host << ":" << ns.port
                << std::endl;
      return 1;
    }
    yarp::RpcClientOptions ro;
    ro.sender = o->name.empty() ? "/periskin/yarp-rpc/" + std::to_string(::getpid()) : o->name;
    ro.version = version;
    ro.timeout_ms = timeout_ms;
    std::unique_ptr<yarp::RpcClient> client;
    try {
      client = std::make_unique<yarp::RpcClient>(*server, ro);
    } catch (const std::exception& e) {
      std::cerr << "periskin: error: yarp-rpc: cannot connect to " << o->port << ": " << e.what() << std::endl;
      return 1;
    }
    // Sends one command and prints the reply; false when none came.
    auto send = [&](const yarp::Bottle& request, bool interactive) -> bool {
      std::optional<yarp::Bottle> reply;
      try {
        reply = client->call(request);
      } catch (const std::exception& e) {
        std::cerr << "periskin: error: yarp-rpc: " << o->port << ": " << e.what() << std::endl;
        return false;
      }
      if (!reply) {
        std::cerr << "yarp-rpc: " << o->port << " acknowledged without a reply" << std::endl;
        return false;
      }
      if (o->json) std::cout << bottle_json(*reply).dump() << std::endl;
      else std::cout << (interactive ? "Response: " : "") << yarp::format_text(*reply) << std::endl;
      return true;
    };
    if (one) return send(*one, false) ? 0 : 1;
    std::string line;
    bool ok = true;
    while (std::getline(std::cin, line)) {
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      try {
        ok = send(yarp::parse_text(line, version), true) && ok;
      } catch (const core::InputError& e) {  // a typo: say so, keep going (as yarp rpc)
        std::cerr << "yarp-rpc: " << e.what() << std::endl;
        ok = false;
      }
    }
    client->close();
    return ok ? 0 : 1;
  };
}

}  // namespace

PERISKIN_CLI_COMMAND("yarp-rpc", "send text Bottle commands to a YARP RPC port and print the replies (like `yarp rpc`)",
                     setup_yarp_rpc);

}  // namespace periskin::cli
