openflipper_add_plugin(subdivider SOURCES plugin.cpp LIBS of_types)
