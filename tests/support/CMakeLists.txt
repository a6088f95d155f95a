# Test-only helpers: where the source tree and ../shared are.
add_library(periskin_test_support INTERFACE)
target_include_directories(periskin_test_support INTERFACE ${CMAKE_SOURCE_DIR})
target_compile_definitions(periskin_test_support INTERFACE
  PERISKIN_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  PERISKIN_BINARY_DIR="${CMAKE_BINARY_DIR}")
