openflipper_add_plugin(smoother SOURCES plugin.cpp tri_laplace.cpp LIBS of_types)
