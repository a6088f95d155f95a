// `periskin yarp-read PORT`: like `yarp read`, reads a remote YARP output port and prints
// each message on its own line, as a text Bottle (`yarp read`'s format; `--envelope` puts
// the Stamp "count time" first) or as one JSON object per line (`--json`: {"stamp":
// {"count", "time"} or null, "sender", "bottle": [...]}, ints and floats as numbers, strings
// as strings, vocabs as {"vocab": "ok"}, blobs as {"blob": "<base64>"}, lists as arrays).
//
// It opens its own input port (`--name`, default /periskin/yarp-read/<pid>), registers it with
// the name server and subscribes by a reverse connection, so no `yarp connect` is needed.
// It stops after --count messages, after --timeout seconds (exit 1 when --count was not
// reached), when the source closes the connection, or on SIGINT/SIGTERM (exit 0).
#include <chrono>
#include <csignal>
#include <ctime>
#include <iostream>

#include <nlohmann/json.hpp>
#include <pthread.h>
#include <unistd.h>

#include "engine/core/error.h"
#include "plugins/yarp/wire/bottle_text.h"
#include "plugins/yarp/wire/input_port.h"
#include "tools/periskin/command.h"
#include "tools/periskin/yarp_bottle_json.h"
#include "tools/periskin/yarp_name_server_option.h"

namespace periskin::cli {

namespace {

struct YarpReadOptions {
  std::string port;
  std::string name;
  std::string nameserver = "127.0.0.1:10000";
  int count = 0;
  double timeout_s = 0;
  bool json = false;
  bool envelope = false;
  bool fast_tcp = false;
  int wire_version = 3;
};

nlohmann::json message_json(const yarp::Message& m) {
  nlohmann::json j;
  j["stamp"] = m.stamp ? nlohmann::json{{"count", m.stamp->count}, {"time", m.stamp->time}} : nlohmann::json();
  j["sender"] = m.sender;
  j["bottle"] = bottle_json(m.bottle);
  return j;
}

CommandAction setup_yarp_read(CLI::App& app) {
  auto o = std::make_shared<YarpReadOptions>();
  app.add_option("port", o->port, "the output port to read, e.g. /icubSim/left_arm/state:o")->required();
  app.add_option("--count", o->count, "stop after this many messages (0: no limit)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--timeout", o->timeout_s, "stop after this many seconds (0: none); exit 1 if --count was not reached")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--json", o->json, "one JSON object per message instead of text Bottles");
  app.add_flag("--envelope", o->envelope, "text: print the Stamp (count time) before each message");
  app.add_option("--name", o->name, "our input port's name (default /periskin/yarp-read/<pid>)");
  app.add_flag("--fast-tcp", o->fast_tcp, "read over fast_tcp (no acks) instead of tcp");
  app.add_option("--wire-version", o->wire_version, "the writer's YARP major version (3 or 4: float tags differ)")
      ->capture_default_str()
      ->check(CLI::IsMember(std::vector<int>{3, 4}));
  add_name_server_option(app, &o->nameserver);
  return [o]() -> int {
    yarp::PortOptions po;
    po.name_server = parse_name_server_option(o->nameserver);
    po.version = o->wire_version == 4 ? yarp::WireVersion::kYarp4 : yarp::WireVersion::kYarp3;
    po.max_input_queue = 4096;
    const std::string name = o->name.empty() ? "/periskin/yarp-read/" + std::to_string(::getpid()) : o->name;
    // Stop signals are taken here, not by the port's threads.
    sigset_t stop;
    sigemptyset(&stop);
    sigaddset(&stop, SIGINT);
    sigaddset(&stop, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &stop, nullptr);
    yarp::InputPort in(name, po);
    try {
      in.open();
      in.connect_from(o->port, o->fast_tcp ? yarp::Carrier::kFastTcp : yarp::Carrier::kTcp);
    } catch (const core::InputError&) {
      throw;
    } catch (const std::exception& e) {
      throw core::InputError(std::string("yarp-read: ") + e.what());
    }
    const auto start = std::chrono::steady_clock::now();
    int got = 0;
    bool connected = false;
    for (;;) {
      if (auto m = in.read_wait(50)) {
        connected = true;  // a message came: the writer was there
        if (o->json) {
          std::cout << message_json(*m).dump() << std::endl;
        } else {
          if (o->envelope && m->stamp) std::cout << m->stamp->count << " " << yarp::format_value(yarp::Value::float64(m->stamp->time)) << " ";
          std::cout << yarp::format_text(m->bottle) << std::endl;
        }
        if (o->count > 0 && ++got >= o->count) return 0;
        continue;
      }
      const bool now = !in.input_names().empty();
      if (connected && !now) return o->count > 0 ? 1 : 0;  // the writer went away
      connected = connected || now;
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (o->timeout_s > 0 && elapsed >= o->timeout_s) {
        if (o->count > 0) {
          std::cerr << "yarp-read: " << got << " of " << o->count << " messages from " << o->port << " within "
                    << o->timeout_s << " s" << std::endl;
          return 1;
        }
        return 0;
      }
      timespec zero{0, 0};
      if (sigtimedwait(&stop, nullptr, &zero) > 0) return 0;
    }
  };
}

}  // namespace

PERISKIN_CLI_COMMAND("yarp-read", "read a YARP output port and print its messages (like `yarp read`)",
                     setup_yarp_read);

}  // namespace periskin::cli
