openflipper_add_plugin(render_shaded SOURCES plugin.cpp LIBS of_render)
