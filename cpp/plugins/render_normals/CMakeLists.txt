openflipper_add_plugin(render_normals SOURCES plugin.cpp LIBS of_render)
