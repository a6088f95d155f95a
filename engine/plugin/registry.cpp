#include "engine/plugin/registry.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "engine/core/error.h"

namespace periskin::plugin {

namespace fs = std::filesystem;

Registry& Registry::instance() {
  static Registry registry;
  return registry;
}

bool Registry::add(const PluginInfo* info) {
  plugins_[info->name] = info;
  origins_[info->name] = "built-in";
  return true;
}

std::vector<const PluginInfo*> Registry::list() const {
  std::vector<const PluginInfo*> out;
  for (const auto& [name, info] : plugins_) out.push_back(info);
  return out;
}

std::string Registry::origin(const std::string& name) const {
  auto it = origins_.find(name);
  return it == origins_.end() ? "" : it->second;
}

const PluginInfo* load_plugin_library(const std::string& path) {
  // RTLD_NODELETE: a refused library stays mapped, so that atexit handlers it may have
  // registered while loading (function-local statics) never point into unmapped code.
  void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
  if (!handle) {
    const char* why = ::dlerror();
    throw core::InputError(path + ": cannot load plugin library: " + (why ? why : "unknown error"));
  }
  using AbiFn = int (*)();
  using InfoFn = const PluginInfo* (*)();
  auto abi_fn = reinterpret_cast<AbiFn>(::dlsym(handle, "periskin_plugin_abi"));
  if (!abi_fn) {
    ::dlclose(handle);
    throw core::InputError(path + ": not a periskin plugin (no periskin_plugin_abi symbol; was it "
                                  "built with PERISKIN_PLUGIN and -DPERISKIN_PLUGIN_SHARED?)");
  }
  const int abi = abi_fn();
  if (abi != PERISKIN_PLUGIN_ABI) {
    ::dlclose(handle);
    std::ostringstream ss;
    ss << path << ": stale plugin: built for plugin ABI " << abi << ", but periskin "
       << PERISKIN_VERSION_STRING << " has plugin ABI " << PERISKIN_PLUGIN_ABI
       << "; rebuild the plugin against this periskin";
    throw core::InputError(ss.str());
  }
  auto info_fn = reinterpret_cast<InfoFn>(::dlsym(handle, "periskin_plugin_info"));
  const PluginInfo* info = info_fn ? info_fn() : nullptr;
  if (!info || !info->schema || !info->create) {
    ::dlclose(handle);
    throw core::InputError(path + ": plugin library exports no valid periskin_plugin_info()");
  }
  // The handle stays open for the life of the process: plugin objects and their code must
  // outlive every use.
  return info;
}

const PluginInfo* Registry::load_shared(const std::string& name) {
  const char* env = std::getenv("PERISKIN_PLUGIN_PATH");
  if (!env || !*env) return nullptr;
  std::stringstream dirs(env);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    for (const std::string& file :
         {"libperiskin_" + name + ".so", "periskin_" + name + ".so", name + ".so"}) {
      const fs::path candidate = fs::path(dir) / file;
      if (!fs::exists(candidate)) continue;
      const PluginInfo* info = load_plugin_library(candidate.string());
      if (name != info->name) {
        throw core::InputError(candidate.string() + ": library registers plugin '" +
                               std::string(info->name) + "', not '" + name + "'");
      }
      plugins_[name] = info;
      origins_[name] = candidate.string();
      return info;
    }
  }
  return nullptr;
}

const PluginInfo& Registry::find(const std::string& name) {
  auto it = plugins_.find(name);
  if (it != plugins_.end()) return *it->second;
  if (const PluginInfo* info = load_shared(name)) return *info;
  std::string builtins;
  for (const auto& [n, info] : plugins_) builtins += (builtins.empty() ? "" : ", ") + n;
  const char* env = std::getenv("PERISKIN_PLUGIN_PATH");
  throw core::InputError("unknown plugin type '" + name + "': not built in (built-in: " +
                         (builtins.empty() ? "none" : builtins) + ") and no libperiskin_" + name +
                         ".so in PERISKIN_PLUGIN_PATH (" +
                         (env && *env ? std::string(env) : std::string("unset")) + ")");
}

}  // namespace periskin::plugin
