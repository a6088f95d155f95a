// The plugin registry: built-in plugins (static registration) and shared libraries found
// on PERISKIN_PLUGIN_PATH.
//
// One macro registers a plugin class; the same source builds either way:
//   PERISKIN_PLUGIN(MyStimulus, "my_stimulus", "one-line description");
// - in-tree (periskin_add_plugin in CMake): a static registrar adds it to the registry;
// - as a shared library (compiled with -DPERISKIN_PLUGIN_SHARED, e.g. periskin_add_shared_plugin
//   from periskinConfig.cmake): the library exports periskin_plugin_abi() and
//   periskin_plugin_info(). The loader looks for libperiskin_<name>.so, periskin_<name>.so
//   or <name>.so in each directory of PERISKIN_PLUGIN_PATH (':'-separated), checks the ABI
//   tag first and refuses a library built for another ABI with a message to rebuild it.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/version.h"
#include "engine/plugin/param_schema.h"
#include "engine/plugin/plugin.h"

namespace periskin::plugin {

struct PluginInfo {
  int abi = 0;
  const char* name = "";
  const char* description = "";
  const char* periskin_version = "";
  Schema (*schema)() = nullptr;
  Plugin* (*create)() = nullptr;
};

class Registry {
 public:
  static Registry& instance();

  bool add(const PluginInfo* info);
  /// A built-in plugin, or one loaded from PERISKIN_PLUGIN_PATH. Throws core::InputError
  /// naming what was searched when not found, or why a library was refused.
  const PluginInfo& find(const std::string& name);
  /// Built-in plugins plus those already loaded, sorted by name.
  std::vector<const PluginInfo*> list() const;
  /// Where a plugin came from ("built-in" or the library path).
  std::string origin(const std::string& name) const;

 private:
  const PluginInfo* load_shared(const std::string& name);
  std::map<std::string, const PluginInfo*> plugins_;
  std::map<std::string, std::string> origins_;
};

/// Loads one shared-library plugin file (checks the ABI tag); exposed for tests and tools.
const PluginInfo* load_plugin_library(const std::string& path);

}  // namespace periskin::plugin

#define PERISKIN_PLUGIN_CAT_(a, b) a##b
#define PERISKIN_PLUGIN_CAT(a, b) PERISKIN_PLUGIN_CAT_(a, b)

#define PERISKIN_PLUGIN_INFO_(Class, plugin_name, plugin_description)                  \
  static ::periskin::plugin::Plugin* PERISKIN_PLUGIN_CAT(periskin_create_, Class)() {  \
    return new Class();                                                                \
  }                                                                                     \
  static const ::periskin::plugin::PluginInfo PERISKIN_PLUGIN_CAT(periskin_info_, Class) = { \
      PERISKIN_PLUGIN_ABI, plugin_name, plugin_description, PERISKIN_VERSION_STRING,    \
      &Class::schema, &PERISKIN_PLUGIN_CAT(periskin_create_, Class)};

#ifdef PERISKIN_PLUGIN_SHARED
#define PERISKIN_PLUGIN(Class, plugin_name, plugin_description)                          \
  PERISKIN_PLUGIN_INFO_(Class, plugin_name, plugin_description)                          \
  extern "C" __attribute__((visibility("default"))) int periskin_plugin_abi() {          \
    return PERISKIN_PLUGIN_ABI;                                                          \
  }                                                                                       \
  extern "C" __attribute__((visibility("default"))) const ::periskin::plugin::PluginInfo* \
  periskin_plugin_info() {                                                                \
    return &PERISKIN_PLUGIN_CAT(periskin_info_, Class);                                  \
  }
#else
#define PERISKIN_PLUGIN(Class, plugin_name, plugin_description)  \
  PERISKIN_PLUGIN_INFO_(Class, plugin_name, plugin_description)  \
  static const bool PERISKIN_PLUGIN_CAT(periskin_registered_, Class) = \
      ::periskin::plugin::Registry::instance().add(&PERISKIN_PLUGIN_CAT(periskin_info_, Class));
#endif
