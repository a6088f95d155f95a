periskin_add_plugin(NAME controller SOURCES controller_plugin.cpp activation_target.cpp)
periskin_add_gtest(NAME controller_test SOURCES test/controller_test.cpp LIBS periskin LABELS unit)
periskin_add_gtest(NAME controller_slow_test SOURCES test/controller_looming_slow_test.cpp
  LIBS periskin LABELS slow)
