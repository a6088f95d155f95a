// Command-line overrides of plugin parameters (`periskin run --set INSTANCE.PARAM=VALUE`), so
// that one world file serves a batch of variants (e.g. the same approaches with the
// controller off: `--set ctl.behaviour=off`). VALUE is YAML (a scalar, `[1, 2]`, `{a: 1}`);
// PARAM may be a dotted path into nested maps (`pps.parts.l_forearm.layout=...`). Values
// are validated by the plugin's schema like the file's own; relative paths in them are
// relative to the world file's folder, as in the file.
#pragma once

#include <string>

#include "engine/world/world_spec.h"

namespace periskin::world {

/// Applies one `INSTANCE.PARAM[.KEY...]=VALUE` override; throws core::InputError naming the
/// override and what was expected (unknown instance, missing '=' or '.', bad YAML).
void apply_param_override(WorldSpec& spec, const std::string& assignment);

}  // namespace periskin::world
