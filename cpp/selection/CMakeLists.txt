# of_selection: picking (Embree BVH per object), the selection base layer
# (metaphors, modes, the type table's selector slots), the mesh and point-cloud
# selectors and the array selector of ArrayObject types.
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
openflipper_add_library(of_selection
  SOURCES view_math.cpp lasso.cpp visibility.cpp visibility_rays.cpp selector.cpp mesh_bvh.cpp mesh_selector.cpp point_cloud_selector.cpp array_selector.cpp
  LIBS of_types
  PRIVATE_LIBS embree TBB::tbb)
