#include "engine/world/world_override.h"

#include <yaml-cpp/yaml.h>

#include <sstream>
#include <vector>

#include "engine/core/error.h"

namespace periskin::world {

void apply_param_override(WorldSpec& spec, const std::string& assignment) {
  const std::string who = "--set '" + assignment + "': ";
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos) throw core::InputError(who + "expected INSTANCE.PARAM=VALUE (no '=')");
  std::vector<std::string> path;
  std::stringstream keys(assignment.substr(0, eq));
  for (std::string k; std::getline(keys, k, '.');) {
    if (k.empty()) throw core::InputError(who + "expected INSTANCE.PARAM=VALUE (an empty name)");
    path.push_back(k);
  }
  if (path.size() < 2) throw core::InputError(who + "expected INSTANCE.PARAM=VALUE (no parameter name)");
  PluginSpec* plugin = nullptr;
  std::string names;
  for (auto& p : spec.plugins) {
    if (p.name == path[0]) plugin = &p;
    names += (names.empty() ? "" : ", ") + p.name;
  }
  if (!plugin) {
    throw core::InputError(who + "no plugin instance '" + path[0] + "' in " + spec.file.string() +
                           " (instances: " + (names.empty() ? "none" : names) + ")");
  }
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw core::InputError(who + "VALUE is not valid YAML (" + e.msg + ")");
  }
  if (!plugin->params || plugin->params.IsNull()) plugin->params = YAML::Node(YAML::NodeType::Map);
  // Walk (and create) the nested maps; node copies share the tree.
  YAML::Node node = plugin->params;
  for (size_t i = 1; i + 1 < path.size(); ++i) {
    if (!node.IsMap()) throw core::InputError(who + "'" + path[i - 1] + "' is not a map");
    YAML::Node child = node[path[i]];
    if (!child.IsDefined() || child.IsNull()) {
      node[path[i]] = YAML::Node(YAML::NodeType::Map);
      child = node[path[i]];
    }
    node.reset(child);
  }
  if (!node.IsMap()) throw core::InputError(who + "'" + path[path.size() - 2] + "' is not a map");
  node[path.back()] = value;
}

}  // namespace periskin::world
