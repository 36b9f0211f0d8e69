openflipper_add_plugin(render_transparency SOURCES plugin.cpp dual_depth_peeling.cpp weighted_oit.cpp LIBS of_render)
