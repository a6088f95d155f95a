#include "engine/runner/plot_script.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>

#include "engine/core/error.h"
#include "engine/core/log.h"

extern char** environ;

namespace periskin::runner {

namespace fs = std::filesystem;

fs::path plot_scripts_dir() {
  if (const char* env = std::getenv("PERISKIN_TOOLS_DIR")) return fs::path(env) / "plot";
#ifdef PERISKIN_SOURCE_TOOLS_DIR
  if (fs::exists(fs::path(PERISKIN_SOURCE_TOOLS_DIR) / "plot")) {
    return fs::path(PERISKIN_SOURCE_TOOLS_DIR) / "plot";
  }
#endif
  return fs::read_symlink("/proc/self/exe").parent_path().parent_path() / "share/periskin/tools/plot";
}

void run_plot_script_or_throw(const std::string& script, const std::vector<std::string>& args) {
  const fs::path path = plot_scripts_dir() / script;
  if (!fs::exists(path)) {
    throw core::Error("plot script not found: " + path.string() + " (set PERISKIN_TOOLS_DIR)");
  }
  // Debian's interpreter first: python3-matplotlib is installed for it, whatever else
  // (pyenv, venvs) comes first on PATH. PERISKIN_PYTHON overrides.
  std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  if (const char* env = std::getenv("PERISKIN_PYTHON")) python = env;
  std::vector<std::string> argv_s = {python, path.string()};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawnp(&pid, python.c_str(), nullptr, nullptr, argv.data(), environ) != 0) {
    throw core::Error("cannot run " + python + " for " + script +
                      " (install python3-matplotlib or set PERISKIN_PYTHON)");
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw core::Error(path.string() + " failed (exit status " +
                      std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                      "); is python3-matplotlib installed?");
  }
}

bool run_plot_script(const std::string& script, const std::vector<std::string>& args) {
  try {
    run_plot_script_or_throw(script, args);
    return true;
  } catch (const std::exception& e) {
    core::log().warn("plot skipped: {}", e.what());
    return false;
  }
}

}  // namespace periskin::runner
