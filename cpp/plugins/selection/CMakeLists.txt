openflipper_add_plugin(selection SOURCES plugin.cpp LIBS of_selection)
