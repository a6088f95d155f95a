# Cross-cutting integration tests (unit tests sit next to the code, in <area>/test/).
# They run the built `periskin` executable; the slow ones build an out-of-tree plugin.
periskin_add_gtest(NAME cli_test SOURCES cli_test.cpp LIBS periskin LABELS integration)
add_dependencies(cli_test periskin_cli)
periskin_add_gtest(NAME out_of_tree_plugin_slow_test SOURCES out_of_tree_plugin_slow_test.cpp
  LIBS periskin LABELS slow)
add_dependencies(out_of_tree_plugin_slow_test periskin_cli periskin)
periskin_add_gtest(NAME robot_world_slow_test SOURCES robot_world_slow_test.cpp
  LIBS periskin LABELS slow)
