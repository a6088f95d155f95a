#include "engine/world/yaml_reader.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "engine/core/error.h"

namespace periskin::world {

namespace {

const char* kind_name(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null: return "nothing";
    case YAML::NodeType::Scalar: return "a scalar";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a map";
    default: return "an undefined node";
  }
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i];
  return out;
}

}  // namespace

std::string Located::describe() const {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsScalar()) {
    std::string s = node.Scalar();
    if (s.size() > 60) s = s.substr(0, 57) + "...";
    return "'" + s + "'";
  }
  return kind_name(node);
}

void Located::fail(const std::string& expected) const {
  const int l = node.IsDefined() ? line() : 0;
  const int c = node.IsDefined() ? column() : 0;
  throw core::InputError(core::location_prefix(file, l, c) + path + ": expected " + expected +
                         ", got " + describe());
}

Located Located::child(const YAML::Node& n, const std::string& key) const {
  return Located{n, file, path.empty() ? key : path + "." + key};
}

Located Located::element(const YAML::Node& n, size_t index) const {
  return Located{n, file, path + "[" + std::to_string(index) + "]"};
}

double Located::as_double() const {
  if (!node.IsScalar()) fail("a number");
  double v = 0.0;
  try {
    v = node.as<double>();
  } catch (const YAML::Exception&) {
    fail("a number");
  }
  if (!std::isfinite(v)) fail("a finite number");
  return v;
}

double Located::as_double(double lo, double hi, const std::string& unit) const {
  const double v = as_double();
  if (v < lo || v > hi) {
    std::ostringstream ss;
    ss << "a number in [" << lo << ", " << hi << "]" << (unit.empty() ? "" : " " + unit);
    fail(ss.str());
  }
  return v;
}

int64_t Located::as_int(int64_t lo, int64_t hi) const {
  std::ostringstream range;
  range << "an integer in [" << lo << ", " << hi << "]";
  if (!node.IsScalar()) fail(range.str());
  int64_t v = 0;
  try {
    v = node.as<int64_t>();
  } catch (const YAML::Exception&) {
    fail(range.str());
  }
  if (v < lo || v > hi) fail(range.str());
  return v;
}

uint64_t Located::as_uint64() const {
  if (!node.IsScalar() || (!node.Scalar().empty() && node.Scalar()[0] == '-')) {
    fail("a non-negative integer");
  }
  try {
    return node.as<uint64_t>();
  } catch (const YAML::Exception&) {
    fail("a non-negative integer below 2^64");
  }
}

bool Located::as_bool() const {
  if (!node.IsScalar()) fail("true or false");
  try {
    return node.as<bool>();
  } catch (const YAML::Exception&) {
    fail("true or false");
  }
}

std::string Located::as_string() const {
  if (!node.IsScalar()) fail("a string");
  return node.Scalar();
}

Vec3 Located::as_vec3() const {
  if (!node.IsSequence() || node.size() != 3) fail("a list of 3 numbers [x, y, z]");
  return Vec3(element(node[0], 0).as_double(), element(node[1], 1).as_double(),
              element(node[2], 2).as_double());
}

std::vector<double> Located::as_doubles(size_t min_size, size_t max_size) const {
  if (!node.IsSequence() || node.size() < min_size || node.size() > max_size) {
    fail("a list of " + (min_size == max_size ? std::to_string(min_size)
                                                 : std::to_string(min_size) + " to " +
                                                       std::to_string(max_size)) +
         " numbers");
  }
  std::vector<double> out;
  for (size_t i = 0; i < node.size(); ++i) out.push_back(element(node[i], i).as_double());
  return out;
}

std::vector<std::string> Located::as_strings(size_t max_size) const {
  if (!node.IsSequence() || node.size() > max_size) {
    fail("a list of at most " + std::to_string(max_size) + " strings");
  }
  std::vector<std::string> out;
  for (size_t i = 0; i < node.size(); ++i) out.push_back(element(node[i], i).as_string());
  return out;
}

MapReader::MapReader(Located map, std::vector<std::string> allowed)
    : map_(std::move(map)), allowed_(std::move(allowed)) {
  if (!map_.node.IsMap()) map_.fail("a map with keys " + join(allowed_));
  std::set<std::string> seen;
  for (const auto& kv : map_.node) {
    Located key{kv.first, map_.file, map_.path};
    if (!kv.first.IsScalar()) key.fail("a plain key");
    const std::string k = kv.first.Scalar();
    if (!seen.insert(k).second) {
      Located dup{kv.first, map_.file, map_.child(kv.first, k).path};
      throw core::InputError(core::location_prefix(dup.file, dup.line(), dup.column()) +
                             dup.path + ": duplicate key '" + k + "'");
    }
  }
}

bool MapReader::has(const std::string& key) const {
  const YAML::Node n = map_.node[key];
  return n.IsDefined();
}

Located MapReader::at(const std::string& key) const { return map_.child(map_.node[key], key); }

Located MapReader::get(const std::string& key) const {
  if (!has(key)) {
    throw core::InputError(core::location_prefix(map_.file, map_.line(), map_.column()) +
                           (map_.path.empty() ? "" : map_.path + ": ") + "missing required key '" +
                           key + "'");
  }
  return at(key);
}

void MapReader::finish() const {
  for (const auto& kv : map_.node) {
    const std::string k = kv.first.Scalar();
    bool ok = false;
    for (const auto& a : allowed_) ok = ok || a == k;
    if (!ok) {
      Located key{kv.first, map_.file, map_.path.empty() ? k : map_.path + "." + k};
      throw core::InputError(core::location_prefix(key.file, key.line(), key.column()) +
                             key.path + ": unknown key '" + k + "' (expected one of: " +
                             join(allowed_) + ")");
    }
  }
}

YAML::Node load_yaml_file(const std::string& file) {
  if (!std::filesystem::exists(file)) {
    throw core::InputError(file + ": no such file");
  }
  if (std::filesystem::is_directory(file)) {
    throw core::InputError(file + ": is a directory, expected a YAML file");
  }
  try {
    return YAML::LoadFile(file);
  } catch (const YAML::ParserException& e) {
    throw core::InputError(core::location_prefix(file, e.mark.line + 1, e.mark.column + 1) +
                           "invalid YAML: " + e.msg);
  } catch (const YAML::BadFile&) {
    throw core::InputError(file + ": cannot read file");
  }
}

}  // namespace periskin::world
