periskin_add_plugin(NAME skin SOURCES skin_plugin.cpp)
# Integration test: the slab demo world end to end (label integration).
periskin_add_gtest(NAME skin_plugin_test SOURCES test/skin_plugin_test.cpp LIBS periskin LABELS integration)
