openflipper_add_plugin(curvature SOURCES plugin.cpp discrete_curvature.cpp LIBS of_types)
