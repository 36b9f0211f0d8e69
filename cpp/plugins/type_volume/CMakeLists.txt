openflipper_add_plugin(type_volume SOURCES plugin.cpp LIBS of_volume)
