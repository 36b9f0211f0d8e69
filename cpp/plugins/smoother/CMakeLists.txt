openflipper_add_plugin(smoother SOURCES plugin.cpp LIBS of_types)
