// Validated reading of YAML documents (world files, plugin parameters).
//
// Every error is one InputError of the form
//   file:line:col: <field path>: expected <what>, got <what was there>
// with 1-based line and column of the offending node. MapReader rejects unknown keys
// (listing the allowed ones) and duplicate keys; numbers must be finite.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "engine/core/frames.h"

namespace periskin::world {

/// A node together with where it is (file and field path) for messages.
struct Located {
  YAML::Node node;
  std::string file;
  std::string path;  ///< e.g. "objects[2].mass"

  [[noreturn]] void fail(const std::string& expected) const;
  std::string describe() const;  ///< the node's text as the user wrote it, shortened

  Located child(const YAML::Node& n, const std::string& key) const;
  Located element(const YAML::Node& n, size_t index) const;

  double as_double() const;
  double as_double(double lo, double hi, const std::string& unit = "") const;
  int64_t as_int(int64_t lo, int64_t hi) const;
  uint64_t as_uint64() const;
  bool as_bool() const;
  std::string as_string() const;
  Vec3 as_vec3() const;
  std::vector<double> as_doubles(size_t min_size, size_t max_size) const;
  std::vector<std::string> as_strings(size_t max_size) const;
  int line() const { return node.Mark().line + 1; }
  int column() const { return node.Mark().column + 1; }
};

/// Reads a YAML map, remembering which keys were used; finish() rejects the others.
class MapReader {
 public:
  MapReader(Located map, std::vector<std::string> allowed);
  bool has(const std::string& key) const;
  Located get(const std::string& key) const;  ///< required
  Located at(const std::string& key) const;   ///< only call when has(key)
  const Located& self() const { return map_; }
  /// Fails on the first key not in the allowed list.
  void finish() const;

 private:
  Located map_;
  std::vector<std::string> allowed_;
};

/// Parses a YAML file (InputError with line/column on a syntax error or a missing file).
YAML::Node load_yaml_file(const std::string& file);

}  // namespace periskin::world
