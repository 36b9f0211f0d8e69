find_package(TBB REQUIRED)
openflipper_add_library(of_types
  SOURCES mesh_object.cpp point_cloud.cpp mesh_build.cpp face_clean.cpp corner_topology.cpp halfedge_write.cpp mesh_info.cpp mesh_object_info.cpp
          mesh_normals.cpp mesh_encoding.cpp point_cloud_encoding.cpp thread_limit.cpp
  LIBS of_core of_memory OpenMeshCore OpenMeshTools
  PRIVATE_LIBS TBB::tbb)
