openflipper_add_plugin(postproc_sobel SOURCES plugin.cpp LIBS of_render)
