openflipper_add_plugin(skeleton SOURCES plugin.cpp LIBS of_types)
