openflipper_add_plugin(type_primitives SOURCES plugin.cpp LIBS of_types)
