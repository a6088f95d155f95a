// A child process for the process-based end-to-end tests: fork/exec with stdout (and stderr)
// captured into a file, and killed (SIGKILL after SIGTERM) when the object goes away, or by
// the kernel when the test process dies (PR_SET_PDEATHSIG), so a failing or killed test
// never leaves a `periskin run` or a name server behind.
#pragma once

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <sys/types.h>

namespace periskin::yarp::test {

class ChildProcess {
 public:
  /// Starts `exe args...`, stdout and stderr into `log` (truncated), stdin from `input`
  /// (empty: /dev/null). Throws on failure.
  ChildProcess(const std::filesystem::path& exe, const std::vector<std::string>& args,
               const std::filesystem::path& log, const std::filesystem::path& input = {});
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  /// Waits up to timeout for the exit; the exit code (128 + signal when killed by one), or
  /// nullopt while it still runs.
  std::optional<int> wait(std::chrono::milliseconds timeout);
  /// SIGTERM, then SIGKILL after grace; returns the exit code. Idempotent.
  int stop(std::chrono::milliseconds grace = std::chrono::milliseconds(2000));
  /// Everything the child wrote so far.
  std::string output() const;
  /// Waits up to timeout for a line of the output that contains `needle`; returns it.
  std::optional<std::string> wait_for_line(const std::string& needle, std::chrono::milliseconds timeout) const;

 private:
  pid_t pid_ = -1;
  std::optional<int> exit_code_;
  std::filesystem::path log_;
};

}  // namespace periskin::yarp::test
