// What a plugin declares about its world-file parameters: name, type, unit, default (or
// required), range or choices, and a one-line description. The runner validates the
// plugin's `params:` block against it (unknown key = error) before Configure, and
// `periskin plugins` prints it.
//
//   static plugin::Schema schema() {
//     plugin::Schema s;
//     s.add("count", plugin::ParamType::kInt, "objects to drop").range(1, 100000).def(10);
//     s.add("height", plugin::ParamType::kDouble, "release height above the target")
//         .unit("m").range(0.0, 10.0).def(0.5);
//     return s;
//   }
#pragma once

#include <yaml-cpp/yaml.h>

#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace periskin::plugin {

enum class ParamType { kBool, kInt, kDouble, kString, kVec3, kDoubleList, kStringList, kMap };
const char* to_string(ParamType t);

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::kDouble;
  std::string description;
  std::string unit_;  ///< "" for dimensionless
  std::optional<YAML::Node> default_;  ///< none: required
  double min_ = -std::numeric_limits<double>::infinity();
  double max_ = std::numeric_limits<double>::infinity();
  std::vector<std::string> choices_;  ///< kString only; empty: any string

  ParamSpec& unit(std::string u) {
    unit_ = std::move(u);
    return *this;
  }
  /// Inclusive range of a number, of every element of a list, or of a list's length... of
  /// numbers only (kInt, kDouble, kVec3, kDoubleList).
  ParamSpec& range(double lo, double hi) {
    min_ = lo;
    max_ = hi;
    return *this;
  }
  ParamSpec& choices(std::vector<std::string> c) {
    choices_ = std::move(c);
    return *this;
  }
  template <class T>
  ParamSpec& def(const T& value) {
    default_ = YAML::Node(value);
    return *this;
  }
  ParamSpec& def_node(YAML::Node n) {
    default_ = std::move(n);
    return *this;
  }
  bool required() const { return !default_.has_value(); }
  nlohmann::json to_json() const;
};

class Schema {
 public:
  ParamSpec& add(std::string name, ParamType type, std::string description);
  const std::vector<ParamSpec>& params() const { return params_; }
  const ParamSpec* find(const std::string& name) const;
  nlohmann::json to_json() const;

 private:
  std::vector<ParamSpec> params_;
};

}  // namespace periskin::plugin
