periskin_add_plugin(NAME camera SOURCES camera_plugin.cpp)

# Tests: the plugin in worlds with robots/icub (unit), `periskin capture` end to end and the
# EGL failure messages of the CLI (integration; they run the built executable).
periskin_add_gtest(NAME camera_test SOURCES test/camera_plugin_test.cpp LIBS periskin LABELS unit)
periskin_add_gtest(NAME camera_cli_test SOURCES test/capture_cli_test.cpp LIBS periskin
  LABELS integration)
if(TARGET camera_cli_test)
  add_dependencies(camera_cli_test periskin_cli)
endif()
