openflipper_add_plugin(type_volume SOURCES plugin.cpp volume_draw.cpp volume_render.cpp volume_selector.cpp
                      LIBS of_volume of_scenegraph of_render of_selection)
