// Paths for tests: the source tree, the build tree, and ../shared (reference material that
// only tests read). Tests that need ../shared call PERISKIN_REQUIRE_SHARED() first, which
// skips the test with a clear message when it is absent.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace periskin::test {

inline std::filesystem::path source_dir() { return PERISKIN_SOURCE_DIR; }
inline std::filesystem::path binary_dir() { return PERISKIN_BINARY_DIR; }

/// ../shared beside the source tree, or $PERISKIN_SHARED_DIR.
inline std::filesystem::path shared_dir() {
  if (const char* env = std::getenv("PERISKIN_SHARED_DIR")) return env;
  return source_dir().parent_path() / "shared";
}

inline bool have_shared() { return std::filesystem::exists(shared_dir() / "reference"); }

}  // namespace periskin::test

#define PERISKIN_REQUIRE_SHARED()                                                        \
  do {                                                                                  \
    if (!::periskin::test::have_shared())                                               \
      GTEST_SKIP() << "reference material not found at "                               \
                   << ::periskin::test::shared_dir() << " (set PERISKIN_SHARED_DIR)";   \
  } while (0)
