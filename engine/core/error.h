// periskin::core errors.
//
// Two kinds of failure leave periskin: bad input (a world file, URDF, mesh, skin file,
// model file, network bytes or CLI arguments that do not say what they must; exit code 2)
// and everything else (exit code 1). Every message names the file and, where known, the
// line, column or field, what was found and what was expected.
#pragma once

#include <stdexcept>
#include <string>

namespace periskin::core {

/// Any periskin failure that is not the user's input.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

/// Bad input: the CLI maps it to exit code 2.
class InputError : public Error {
 public:
  explicit InputError(const std::string& message) : Error(message) {}
};

/// "file:line:col: " (line/col 1-based; omitted when 0), the prefix of located messages.
std::string location_prefix(const std::string& file, int line = 0, int column = 0);

}  // namespace periskin::core
