cmake_minimum_required(VERSION 3.22)
project(periskin VERSION 0.1.0 LANGUAGES C CXX)

# periskin: a Bullet-based robot simulator with an artificial-skin plugin.
# Layout (fixed): engine/ plugins/ robots/ worlds/ tests/ tools/ docs/.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(PERISKIN_BUILD_TESTS "Build the test suite" ON)

# --- dependencies: Debian 12 packages only (see tools/setup/install-deps.sh) ---
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)  # double precision
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(assimp REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc video calib3d)  # plugins/vision
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)                # tools/viewer
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)               # tools/viewer

include(cmake/periskin_helpers.cmake)
include(cmake/periskin_plugin.cmake)

if(PERISKIN_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
  add_subdirectory(tests/support)
endif()

add_subdirectory(engine)

# Every plugin folder with a CMakeLists.txt is built in-tree.
file(GLOB periskin_plugin_lists CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/plugins/*/CMakeLists.txt)
list(SORT periskin_plugin_lists)
foreach(list_file ${periskin_plugin_lists})
  get_filename_component(dir ${list_file} DIRECTORY)
  add_subdirectory(${dir})
endforeach()

add_subdirectory(tools)
if(PERISKIN_BUILD_TESTS)
  add_subdirectory(tests)
endif()

periskin_finalize_plugins()
