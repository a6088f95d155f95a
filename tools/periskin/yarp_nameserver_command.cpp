// `periskin yarp-nameserver`: runs our YARP-compatible name server (plugins/yarp) until
// SIGINT/SIGTERM, so that YARP tools and periskin ports can find each other without a
// YARP installation. Point YARP tools at it with `yarp conf 127.0.0.1 <port>`.
#include <csignal>
#include <iostream>

#include <pthread.h>

#include "engine/core/error.h"
#include "plugins/yarp/wire/name_server.h"
#include "tools/periskin/command.h"

namespace periskin::cli {

namespace {

CommandAction setup_yarp_nameserver(CLI::App& app) {
  auto options = std::make_shared<yarp::NameServerOptions>();
  app.add_option("--port", options->port, "TCP port to listen on (YARP's default is 10000; 0: a free one, printed)")
      ->capture_default_str()
      ->check(CLI::Range(0, 65535));
  app.add_option("--host", options->host, "address to listen on and to register for itself")
      ->capture_default_str();
  return [options]() -> int {
    // Block the stop signals in every thread, then wait for one here.
    sigset_t stop;
    sigemptyset(&stop);
    sigaddset(&stop, SIGINT);
    sigaddset(&stop, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &stop, nullptr);
    yarp::NameServer server(*options);
    try {
      server.start();
    } catch (const core::Error& e) {
      throw core::InputError(std::string(e.what()) + " (is another name server running? try --port)");
    }
    std::cout << "yarp name server on " << options->host << ":" << server.port()
              << " (YARP tools: yarp conf " << options->host << " " << server.port() << "); Ctrl-C stops it"
              << std::endl;
    int sig = 0;
    sigwait(&stop, &sig);
    server.stop();
    return 0;
  };
}

}  // namespace

PERISKIN_CLI_COMMAND("yarp-nameserver", "run a YARP-compatible name server (yarpserver's text protocol)",
                     setup_yarp_nameserver);

}  // namespace periskin::cli
