periskin_add_plugin(NAME skin SOURCES skin_plugin.cpp)
# Integration test: the slab demo world end to end (label integration).
periskin_add_gtest(NAME skin_plugin_test SOURCES test/skin_plugin_test.cpp LIBS periskin LABELS integration)
# robots/icub with its generated skin: approach and press on the forearm (label slow).
periskin_add_gtest(NAME skin_icub_slow_test SOURCES test/icub_skin_slow_test.cpp LIBS periskin LABELS slow)
