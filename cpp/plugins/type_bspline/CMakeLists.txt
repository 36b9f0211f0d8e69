openflipper_add_plugin(type_bspline SOURCES plugin.cpp LIBS of_types)
