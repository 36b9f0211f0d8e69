openflipper_add_plugin(render_depth SOURCES plugin.cpp LIBS of_render)
