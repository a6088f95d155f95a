// periskin version and plugin ABI tag.
#pragma once

#define PERISKIN_VERSION_STRING "0.1.0"

// Bumped whenever the plugin interface (engine/plugin, engine/bus, the world views) changes
// in a way that breaks compiled plugins. A shared-library plugin built against another ABI
// is refused at load time with a message that says to rebuild it.
#ifndef PERISKIN_PLUGIN_ABI  // overridable only to build a deliberately stale plugin in tests
#define PERISKIN_PLUGIN_ABI 1
#endif

namespace periskin {
inline constexpr const char* kVersion = PERISKIN_VERSION_STRING;
inline constexpr int kPluginAbi = PERISKIN_PLUGIN_ABI;
}  // namespace periskin
