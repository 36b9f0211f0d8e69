find_package(Eigen3 3.3 REQUIRED NO_MODULE)
openflipper_add_plugin(bspline SOURCES plugin.cpp curve_fit.cpp parameter_selection.cpp LIBS of_types Eigen3::Eigen)
