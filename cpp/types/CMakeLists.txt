openflipper_add_library(of_types
  SOURCES mesh_object.cpp point_cloud.cpp mesh_build.cpp mesh_info.cpp
  LIBS of_core OpenMeshCore OpenMeshTools)
