openflipper_add_plugin(primitives SOURCES plugin.cpp LIBS of_types)
