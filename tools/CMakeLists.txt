# tools: the periskin CLI and benchmarks
# The viewer library (GLFW + Dear ImGui) joins the CLI through PERISKIN_CLI_LIBS.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/viewer/CMakeLists.txt)
  add_subdirectory(viewer)
endif()
add_subdirectory(periskin)
