openflipper_add_plugin(subdivider SOURCES plugin.cpp region_subdivision.cpp LIBS of_types)
