openflipper_add_plugin(primitive_objects SOURCES plugin.cpp LIBS of_types)
