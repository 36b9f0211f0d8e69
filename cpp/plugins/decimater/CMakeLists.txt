openflipper_add_plugin(decimater SOURCES plugin.cpp LIBS of_types)
