#include "engine/plugin/param_schema.h"

#include <cmath>

#include "engine/core/error.h"

namespace periskin::plugin {

const char* to_string(ParamType t) {
  switch (t) {
    case ParamType::kBool: return "bool";
    case ParamType::kInt: return "int";
    case ParamType::kDouble: return "double";
    case ParamType::kString: return "string";
    case ParamType::kVec3: return "vec3";
    case ParamType::kDoubleList: return "double list";
    case ParamType::kStringList: return "string list";
    case ParamType::kMap: return "map";
  }
  return "?";
}

namespace {

nlohmann::json yaml_to_json(const YAML::Node& n) {
  if (n.IsScalar()) {
    const std::string& s = n.Scalar();
    try {
      size_t pos = 0;
      const long long i = std::stoll(s, &pos);
      if (pos == s.size()) return i;
    } catch (...) {
    }
    try {
      size_t pos = 0;
      const double d = std::stod(s, &pos);
      if (pos == s.size() && std::isfinite(d)) return d;
    } catch (...) {
    }
    if (s == "true") return true;
    if (s == "false") return false;
    return s;
  }
  if (n.IsSequence()) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& e : n) a.push_back(yaml_to_json(e));
    return a;
  }
  if (n.IsMap()) {
    nlohmann::json o = nlohmann::json::object();
    for (const auto& kv : n) o[kv.first.Scalar()] = yaml_to_json(kv.second);
    return o;
  }
  return nullptr;
}

}  // namespace

nlohmann::json ParamSpec::to_json() const {
  nlohmann::json j;
  j["name"] = name;
  j["type"] = plugin::to_string(type);
  j["description"] = description;
  if (!unit_.empty()) j["unit"] = unit_;
  j["required"] = required();
  if (default_) j["default"] = yaml_to_json(*default_);
  if (std::isfinite(min_)) j["min"] = min_;
  if (std::isfinite(max_)) j["max"] = max_;
  if (!choices_.empty()) j["choices"] = choices_;
  return j;
}

ParamSpec& Schema::add(std::string name, ParamType type, std::string description) {
  if (find(name)) throw core::Error("parameter '" + name + "' declared twice");
  ParamSpec p;
  p.name = std::move(name);
  p.type = type;
  p.description = std::move(description);
  params_.push_back(std::move(p));
  return params_.back();
}

const ParamSpec* Schema::find(const std::string& name) const {
  for (const auto& p : params_) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

nlohmann::json Schema::to_json() const {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& p : params_) a.push_back(p.to_json());
  return a;
}

// Exposed for Params::to_json.
nlohmann::json param_yaml_to_json(const YAML::Node& n) { return yaml_to_json(n); }

}  // namespace periskin::plugin
