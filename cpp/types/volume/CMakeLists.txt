# Volume meshes (tetrahedral, hexahedral, polyhedral): the cell complex, its
# topology builds and kernels. Its own library so the surface-mesh core stays lean.
openflipper_add_library(of_volume
  SOURCES cell_shapes.cpp volume_topology.cpp volume_adjacency.cpp volume_properties.cpp volume_mesh.cpp
          cell_geometry.cpp volume_boundary.cpp volume_info.cpp volume_view.cpp volume_encode.cpp cell_orientation.cpp
  LIBS of_types
  PRIVATE_LIBS TBB::tbb)
