# plugins/vision: marker_tracker (HSV colour marker) and object_tracker (background differencing,
# CamShift, stereo triangulation, Kalman filter), both publishing vision/<instance>/markers
# and vision/<instance>/sources (README.md).
periskin_add_plugin(NAME vision
  SOURCES marker_tracker_plugin.cpp object_tracker_plugin.cpp stereo_pair.cpp track_output.cpp
          constant_velocity_filter.cpp
  LIBS ${OpenCV_LIBS})
periskin_add_gtest(NAME vision_test SOURCES test/marker_tracker_test.cpp test/object_tracker_test.cpp
  test/constant_velocity_filter_test.cpp LIBS periskin LABELS unit)
# worlds/external_objects_visual.yaml shortened to 20 s (~35 s) and worlds/double_touch_visual.yaml
# to 12 s (~15 s) (label slow).
periskin_add_gtest(NAME vision_slow_test SOURCES test/external_objects_visual_slow_test.cpp LIBS periskin
  LABELS slow)
