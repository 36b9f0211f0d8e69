find_package(TBB REQUIRED)
openflipper_add_plugin(meshcompare SOURCES plugin.cpp mesh_distance.cpp LIBS of_types TBB::tbb)
