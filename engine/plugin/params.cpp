#include "engine/plugin/params.h"

#include <cmath>
#include <sstream>

#include "engine/core/error.h"

namespace periskin::plugin {

nlohmann::json param_yaml_to_json(const YAML::Node& n);

namespace {

std::string range_text(const ParamSpec& p) {
  std::ostringstream ss;
  if (std::isfinite(p.min_) || std::isfinite(p.max_)) {
    ss << " in [" << p.min_ << ", " << p.max_ << "]";
  }
  if (!p.unit_.empty()) ss << " " << p.unit_;
  return ss.str();
}

void check_number(const ParamSpec& p, const world::Located& at, double v) {
  if (v < p.min_ || v > p.max_) at.fail(std::string("a number") + range_text(p));
}

// Checks one value against its declaration; fails with a located message.
void check_value(const ParamSpec& p, const world::Located& at) {
  switch (p.type) {
    case ParamType::kBool: at.as_bool(); break;
    case ParamType::kInt: {
      const double lo = std::isfinite(p.min_) ? p.min_ : -9.0e18;
      const double hi = std::isfinite(p.max_) ? p.max_ : 9.0e18;
      at.as_int(static_cast<int64_t>(std::ceil(lo)), static_cast<int64_t>(std::floor(hi)));
      break;
    }
    case ParamType::kDouble: check_number(p, at, at.as_double()); break;
    case ParamType::kString: {
      const std::string s = at.as_string();
      if (!p.choices_.empty()) {
        bool ok = false;
        std::string list;
        for (const auto& c : p.choices_) {
          ok = ok || c == s;
          list += (list.empty() ? "" : ", ") + c;
        }
        if (!ok) at.fail("one of " + list);
      }
      break;
    }
    case ParamType::kVec3: {
      const Vec3 v = at.as_vec3();
      for (int i = 0; i < 3; ++i) check_number(p, at.element(at.node[i], i), v[i]);
      break;
    }
    case ParamType::kDoubleList: {
      const auto v = at.as_doubles(0, 1000000);
      for (size_t i = 0; i < v.size(); ++i) check_number(p, at.element(at.node[i], i), v[i]);
      break;
    }
    case ParamType::kStringList: at.as_strings(1000000); break;
    case ParamType::kMap:
      if (!at.node.IsMap()) at.fail("a map");
      break;
  }
}

}  // namespace

Params Params::validate(const Schema& schema, const world::Located& where) {
  Params out;
  out.schema_ = schema;
  out.where_ = where;
  const YAML::Node& block = where.node;
  if (block.IsDefined() && !block.IsNull() && !block.IsMap()) where.fail("a map of parameters");
  // Unknown keys first: a misspelt name is the most common mistake.
  if (block.IsMap()) {
    for (const auto& kv : block) {
      const std::string key = kv.first.Scalar();
      if (!out.schema_.find(key)) {
        std::string names;
        for (const auto& p : out.schema_.params()) names += (names.empty() ? "" : ", ") + p.name;
        world::Located k{kv.first, where.file, where.path + "." + key};
        throw core::InputError(core::location_prefix(k.file, k.line(), k.column()) + k.path +
                               ": unknown parameter '" + key + "' (expected one of: " +
                               (names.empty() ? "no parameters" : names) + ")");
      }
    }
  }
  for (const auto& p : out.schema_.params()) {
    Value v;
    v.spec = &p;
    const bool present = block.IsMap() && block[p.name].IsDefined();
    if (present) {
      v.at = where.child(block[p.name], p.name);
      v.given = true;
      check_value(p, v.at);
    } else if (p.default_) {
      v.at = world::Located{*p.default_, where.file, where.path + "." + p.name};
    } else {
      const int line = where.node.IsDefined() ? where.line() : 0;
      const int col = where.node.IsDefined() ? where.column() : 0;
      throw core::InputError(core::location_prefix(where.file, line, col) + where.path +
                             ": missing required parameter '" + p.name + "' (" +
                             to_string(p.type) + range_text(p) + ": " + p.description + ")");
    }
    out.values_[p.name] = v;
  }
  // Re-point specs at our own copy of the schema.
  for (auto& [name, v] : out.values_) v.spec = out.schema_.find(name);
  return out;
}

const Params::Value& Params::value(const std::string& name, ParamType type) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw core::Error("plugin asked for undeclared parameter '" + name + "'");
  if (type != it->second.spec->type && type != ParamType::kMap) {
    throw core::Error("plugin read parameter '" + name + "' as " + to_string(type) +
                      " but declared it as " + to_string(it->second.spec->type));
  }
  return it->second;
}

bool Params::get_bool(const std::string& n) const { return value(n, ParamType::kBool).at.as_bool(); }
int64_t Params::get_int(const std::string& n) const {
  return value(n, ParamType::kInt).at.as_int(INT64_MIN, INT64_MAX);
}
double Params::get_double(const std::string& n) const {
  return value(n, ParamType::kDouble).at.as_double();
}
std::string Params::get_string(const std::string& n) const {
  return value(n, ParamType::kString).at.as_string();
}
Vec3 Params::get_vec3(const std::string& n) const { return value(n, ParamType::kVec3).at.as_vec3(); }
std::vector<double> Params::get_doubles(const std::string& n) const {
  return value(n, ParamType::kDoubleList).at.as_doubles(0, 1000000);
}
std::vector<std::string> Params::get_strings(const std::string& n) const {
  return value(n, ParamType::kStringList).at.as_strings(1000000);
}
world::Located Params::get_node(const std::string& n) const { return value(n, ParamType::kMap).at; }
bool Params::given(const std::string& n) const { return value(n, ParamType::kMap).given; }

nlohmann::json Params::to_json() const {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, v] : values_) j[name] = param_yaml_to_json(v.at.node);
  return j;
}

void Params::fail(const std::string& name, const std::string& expected) const {
  value(name, ParamType::kMap).at.fail(expected);
}

}  // namespace periskin::plugin
