openflipper_add_plugin(volume SOURCES plugin.cpp LIBS of_volume)
