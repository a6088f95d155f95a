// periskin plugins [--json]: the registered plugins and their parameters.
#include <iostream>
#include <memory>

#include "engine/plugin/registry.h"
#include "tools/periskin/command.h"

namespace periskin::cli {
namespace {

int list_plugins(bool json, const std::vector<std::string>& load) {
  auto& reg = plugin::Registry::instance();
  for (const auto& name : load) reg.find(name);
  nlohmann::json all = nlohmann::json::array();
  for (const auto* info : reg.list()) {
    all.push_back({{"name", info->name},
                   {"description", info->description},
                   {"origin", reg.origin(info->name)},
                   {"params", info->schema().to_json()}});
  }
  if (json) {
    std::cout << all.dump(2) << "\n";
    return 0;
  }
  for (const auto& p : all) {
    std::cout << p["name"].get<std::string>() << " — " << p["description"].get<std::string>()
              << " (" << p["origin"].get<std::string>() << ")\n";
    for (const auto& q : p["params"]) {
      std::cout << "    " << q["name"].get<std::string>() << " (" << q["type"].get<std::string>();
      if (q.contains("unit")) std::cout << ", " << q["unit"].get<std::string>();
      std::cout << ")";
      if (q.contains("default")) std::cout << " = " << q["default"].dump();
      else std::cout << " required";
      if (q.contains("min") || q.contains("max")) {
        std::cout << " in [" << (q.contains("min") ? q["min"].dump() : "-inf") << ", "
                  << (q.contains("max") ? q["max"].dump() : "inf") << "]";
      }
      std::cout << ": " << q["description"].get<std::string>() << "\n";
    }
  }
  return 0;
}

CommandAction setup(CLI::App& app) {
  auto json = std::make_shared<bool>(false);
  auto load = std::make_shared<std::vector<std::string>>();
  app.add_flag("--json", *json, "print JSON");
  app.add_option("--load", *load, "also load these plugins from PERISKIN_PLUGIN_PATH");
  return [json, load] { return list_plugins(*json, *load); };
}

PERISKIN_CLI_COMMAND("plugins", "list plugins and their parameters", setup);

}  // namespace
}  // namespace periskin::cli
