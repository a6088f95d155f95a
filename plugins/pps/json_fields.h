// Strict reading of JSON objects for pps parameter blocks and model files.
//
// JsonFields wraps one JSON object and a location string ("model.json: params"): get()
// reads a typed, optional field; require() a mandatory one; finish() rejects keys that were
// never read. Every failure is a core::InputError naming the location, the key, what was
// found and what was expected. Numbers must be finite.
#pragma once

#include <cmath>
#include <cstdint>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/core/error.h"

namespace periskin::pps::detail {

class JsonFields {
 public:
  JsonFields(const nlohmann::json& j, std::string where) : j_(j), where_(std::move(where)) {
    if (!j_.is_object()) fail("", "a JSON object", j_);
  }

  bool has(const std::string& key) const { return j_.contains(key); }
  const nlohmann::json& raw(const std::string& key) {
    seen_.insert(key);
    if (!j_.contains(key)) throw core::InputError(where_ + ": missing field '" + key + "'");
    return j_.at(key);
  }

  void get(const std::string& key, double& out) {
    if (!has(key)) return;
    const auto& v = raw(key);
    if (!v.is_number()) fail(key, "a number", v);
    out = v.get<double>();
    if (!std::isfinite(out)) fail(key, "a finite number", v);
  }
  void get(const std::string& key, int& out) {
    if (!has(key)) return;
    const auto& v = raw(key);
    if (!v.is_number_integer()) fail(key, "an integer", v);
    out = v.get<int>();
  }
  void get(const std::string& key, uint64_t& out) {
    if (!has(key)) return;
    const auto& v = raw(key);
    if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<int64_t>() >= 0))
      fail(key, "a non-negative integer", v);
    out = v.get<uint64_t>();
  }
  void get(const std::string& key, bool& out) {
    if (!has(key)) return;
    const auto& v = raw(key);
    if (!v.is_boolean()) fail(key, "true or false", v);
    out = v.get<bool>();
  }
  void get(const std::string& key, std::string& out) {
    if (!has(key)) return;
    const auto& v = raw(key);
    if (!v.is_string()) fail(key, "a string", v);
    out = v.get<std::string>();
  }
  template <class T>
  void require(const std::string& key, T& out) {
    if (!has(key)) throw core::InputError(where_ + ": missing field '" + key + "'");
    get(key, out);
  }

  /// Throws if the object has a key that no get()/raw() asked for.
  void finish() const {
    for (auto it = j_.begin(); it != j_.end(); ++it) {
      if (!seen_.count(it.key()))
        throw core::InputError(where_ + ": unknown field '" + it.key() + "'");
    }
  }

  [[noreturn]] void fail(const std::string& key, const std::string& expected,
                         const nlohmann::json& found) const {
    std::string f = found.dump();
    if (f.size() > 60) f = f.substr(0, 57) + "...";
    throw core::InputError(where_ + (key.empty() ? "" : ": field '" + key + "'") + ": expected " +
                           expected + ", found " + f);
  }
  const std::string& where() const { return where_; }

 private:
  const nlohmann::json& j_;
  std::string where_;
  std::set<std::string> seen_;
};

}  // namespace periskin::pps::detail
