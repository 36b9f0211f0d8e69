openflipper_add_plugin(remesher SOURCES plugin.cpp isotropic.cpp LIBS of_types)
