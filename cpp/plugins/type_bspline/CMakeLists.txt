openflipper_add_plugin(type_bspline SOURCES plugin.cpp bspline_drawing.cpp bspline_gpu.cpp bspline_node.cpp bspline_selector.cpp
                       LIBS of_types of_scenegraph of_render of_selection)
