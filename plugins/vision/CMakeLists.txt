periskin_add_plugin(NAME vision SOURCES marker_tracker_plugin.cpp)
periskin_add_gtest(NAME vision_test SOURCES test/marker_tracker_test.cpp LIBS periskin LABELS unit)
