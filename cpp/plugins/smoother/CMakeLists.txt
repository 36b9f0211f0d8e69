find_package(TBB REQUIRED)
openflipper_add_plugin(smoother SOURCES plugin.cpp jacobi_laplace.cpp one_ring.cpp tri_laplace.cpp LIBS of_types TBB::tbb)
