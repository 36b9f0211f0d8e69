openflipper_add_plugin(type_pointcloud SOURCES plugin.cpp LIBS of_types)
