periskin_add_plugin(NAME attach SOURCES attach_plugin.cpp)
# robots/icub with a marker on the moving fingertip (label unit).
periskin_add_gtest(NAME attach_test SOURCES test/attach_test.cpp LIBS periskin LABELS unit)
