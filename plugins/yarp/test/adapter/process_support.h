// Helpers of the process-based adapter tests (adapter_processes_slow_test.cpp): the
// `periskin` executable, our name server as a child process on a free port, a fresh
// temporary folder, and JSON Lines files.
#pragma once

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <unistd.h>

#include "plugins/yarp/test/support/child_process.h"
#include "tests/support/test_paths.h"

namespace periskin::yarp::test {

inline std::filesystem::path periskin_exe() { return periskin::test::binary_dir() / "bin" / "periskin"; }

/// An empty folder of this test process: <tmp>/periskin_yarp_<tag>_<pid>.
inline std::filesystem::path fresh_dir(const std::string& tag) {
  const auto dir = std::filesystem::temp_directory_path() / ("periskin_yarp_" + tag + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// `periskin yarp-nameserver --port 0` (a free port, printed on its first line).
struct NameServerProcess {
  std::unique_ptr<ChildProcess> process;
  int port = 0;
  std::string address() const { return "127.0.0.1:" + std::to_string(port); }
};

inline NameServerProcess start_name_server_process(const std::filesystem::path& dir) {
  NameServerProcess ns;
  ns.process = std::make_unique<ChildProcess>(periskin_exe(), std::vector<std::string>{"yarp-nameserver", "--port", "0"},
                                              dir / "nameserver.log");
  const auto line = ns.process->wait_for_line("yarp name server on 127.0.0.1:", std::chrono::seconds(20));
  if (line) ns.port = std::stoi(line->substr(line->find("127.0.0.1:") + 10));
  return ns;
}

inline std::vector<nlohmann::json> read_json_lines(const std::filesystem::path& file) {
  std::vector<nlohmann::json> out;
  std::ifstream f(file);
  std::string line;
  while (std::getline(f, line)) {
    if (line.empty()) continue;
    auto j = nlohmann::json::parse(line, nullptr, false);
    if (!j.is_discarded()) out.push_back(std::move(j));
  }
  return out;
}

}  // namespace periskin::yarp::test
