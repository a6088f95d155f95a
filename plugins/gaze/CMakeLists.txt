periskin_add_plugin(NAME gaze SOURCES gaze_plugin.cpp)
# robots/icub, the camera, object_tracker and gaze: a moving object stays near the image
# centres; bad joint names are located errors (label unit).
periskin_add_gtest(NAME gaze_test SOURCES test/gaze_test.cpp LIBS periskin LABELS unit)
