periskin_add_plugin(NAME stimulus SOURCES drop_stimulus.cpp)
