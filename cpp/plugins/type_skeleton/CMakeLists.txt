openflipper_add_plugin(type_skeleton SOURCES plugin.cpp LIBS of_types)
