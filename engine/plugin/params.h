// A plugin's validated parameters: every declared parameter has a value (given or default)
// of the declared type and range. Getters throw core::Error for an undeclared name or a
// getter of the wrong type (a bug in the plugin, not bad input).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "engine/core/frames.h"
#include "engine/plugin/param_schema.h"
#include "engine/world/yaml_reader.h"

namespace periskin::plugin {

class Params {
 public:
  /// Validates `block` (the `params:` map, possibly null) located at `where` against schema.
  static Params validate(const Schema& schema, const world::Located& where);

  bool get_bool(const std::string& name) const;
  int64_t get_int(const std::string& name) const;
  double get_double(const std::string& name) const;
  std::string get_string(const std::string& name) const;
  Vec3 get_vec3(const std::string& name) const;
  std::vector<double> get_doubles(const std::string& name) const;
  std::vector<std::string> get_strings(const std::string& name) const;
  /// A kMap parameter (or any parameter) as located YAML, for plugins with nested blocks.
  world::Located get_node(const std::string& name) const;
  /// True when the world file gave the parameter (false: the default is used).
  bool given(const std::string& name) const;
  /// The parameters as JSON (for summary.json).
  nlohmann::json to_json() const;

  /// A located error about one parameter (for checks the schema cannot express).
  [[noreturn]] void fail(const std::string& name, const std::string& expected) const;

 private:
  struct Value {
    const ParamSpec* spec = nullptr;
    world::Located at;
    bool given = false;
  };
  const Value& value(const std::string& name, ParamType type) const;
  Schema schema_;
  std::map<std::string, Value> values_;
  world::Located where_;
};

}  // namespace periskin::plugin
