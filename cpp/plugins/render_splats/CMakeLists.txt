openflipper_add_plugin(render_splats SOURCES plugin.cpp splat_renderer.cpp LIBS of_render)
