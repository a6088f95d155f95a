// Runs a shell command for integration tests and captures its exit code and output.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace periskin::test {

struct CommandResult {
  int rc = -1;
  std::string output;  ///< stdout and stderr together
};

/// Runs `command` through /bin/sh under `timeout` (seconds), stderr merged into stdout.
inline CommandResult run_command(const std::string& command, int timeout_s = 120) {
  const std::string full = "timeout " + std::to_string(timeout_s) + " " + command + " 2>&1";
  CommandResult r;
  FILE* pipe = ::popen(full.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
  const int status = ::pclose(pipe);
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline std::string quoted(const std::string& s) { return "'" + s + "'"; }

}  // namespace periskin::test
