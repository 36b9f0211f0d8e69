openflipper_add_plugin(render_classic SOURCES plugin.cpp LIBS of_render)
