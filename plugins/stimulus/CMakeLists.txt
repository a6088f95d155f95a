periskin_add_plugin(NAME stimulus SOURCES drop_stimulus.cpp looming_stimulus.cpp
  double_touch_stimulus.cpp shower_stimulus.cpp approach_recede_stimulus.cpp)
periskin_add_gtest(NAME stimulus_slow_test SOURCES test/looming_slow_test.cpp
  test/double_touch_slow_test.cpp LIBS periskin LABELS slow)
