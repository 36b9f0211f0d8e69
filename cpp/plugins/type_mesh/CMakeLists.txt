openflipper_add_plugin(type_mesh SOURCES plugin.cpp LIBS of_types of_scenegraph of_render of_selection)
