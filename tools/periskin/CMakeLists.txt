# The `periskin` executable: main.cpp, every *_command.cpp in this folder and every
# benchmark in tools/bench, linked with libperiskin and all in-tree plugins (their
# registrations fill the static registry).
file(GLOB periskin_cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
  ${CMAKE_SOURCE_DIR}/tools/bench/*.cpp)
add_executable(periskin_cli ${periskin_cli_sources})
set_target_properties(periskin_cli PROPERTIES OUTPUT_NAME periskin)
get_property(cli_libs GLOBAL PROPERTY PERISKIN_CLI_LIBS)
target_link_libraries(periskin_cli PRIVATE periskin CLI11::CLI11 PkgConfig::BULLET ${cli_libs})
periskin_link_builtin_plugins(periskin_cli)
target_include_directories(periskin_cli PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_definitions(periskin_cli PRIVATE PERISKIN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
