periskin_add_plugin(NAME recorder SOURCES recorder_plugin.cpp replay_plugin.cpp)
