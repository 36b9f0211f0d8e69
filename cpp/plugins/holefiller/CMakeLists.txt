find_package(Eigen3 3.3 REQUIRED NO_MODULE)
openflipper_add_plugin(holefiller SOURCES plugin.cpp hole_filler.cpp hole_triangulation.cpp fairing.cpp LIBS of_types Eigen3::Eigen)
