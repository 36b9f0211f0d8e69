openflipper_add_plugin(repair SOURCES plugin.cpp array_repair.cpp degenerate_faces.cpp normals.cpp LIBS of_types)
