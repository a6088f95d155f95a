periskin_add_plugin(NAME timeline SOURCES timeline_plugin.cpp)
periskin_add_gtest(NAME timeline_test SOURCES test/timeline_test.cpp LIBS periskin LABELS unit)
