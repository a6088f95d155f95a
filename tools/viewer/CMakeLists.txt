# tools/viewer: the interactive viewer (GLFW window, engine/render, Dear ImGui panels), a
# static library that the `periskin` CLI links (PERISKIN_CLI_LIBS); its command is
# tools/periskin/view_command.cpp. Tests: test/viewer_test.cpp (unit, no display) and
# test/viewer_xvfb_test.cpp (integration: the viewer under Xvfb, scripted input).
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
file(GLOB viewer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(periskin_viewer STATIC ${viewer_sources})
target_link_libraries(periskin_viewer PUBLIC periskin PRIVATE PkgConfig::GLFW PkgConfig::IMGUI OpenGL::OpenGL OpenGL::EGL)
target_include_directories(periskin_viewer PUBLIC ${CMAKE_SOURCE_DIR})
set_property(GLOBAL APPEND PROPERTY PERISKIN_CLI_LIBS periskin_viewer)

if(PERISKIN_BUILD_TESTS)
  periskin_add_gtest(NAME viewer_test SOURCES test/viewer_test.cpp test/viewer_test_world.cpp
    LIBS periskin_viewer periskin_pps_core LABELS unit)
  # Runs bin/periskin under Xvfb: periskin_cli must be built first.
  periskin_add_gtest(NAME viewer_xvfb_test SOURCES test/viewer_xvfb_test.cpp test/viewer_test_world.cpp
    LIBS periskin_viewer periskin_pps_core LABELS integration)
  add_dependencies(viewer_xvfb_test periskin_cli)
  target_compile_definitions(viewer_xvfb_test PRIVATE
    PERISKIN_CLI_PATH="$<TARGET_FILE:periskin_cli>"
    PERISKIN_ARTIFACTS_DIR="${CMAKE_BINARY_DIR}/test-artifacts/viewer")
endif()
