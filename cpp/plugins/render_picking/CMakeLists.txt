openflipper_add_plugin(render_picking SOURCES plugin.cpp LIBS of_render)
