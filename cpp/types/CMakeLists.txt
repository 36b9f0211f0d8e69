find_package(TBB REQUIRED)
find_package(nanoflann REQUIRED)  # Debian: libnanoflann-dev (header only)
# B-spline curves and surfaces, primitive objects (their types are registered by plug-ins).
set(OF_SPLINE_SOURCES bspline_basis.cpp bspline_curve.cpp bspline_surface.cpp bspline_refine.cpp bspline_edit.cpp
    bspline_objects.cpp bspline_codec.cpp bspline_tessellate.cpp primitive_objects.cpp primitive_fields.cpp)
openflipper_add_library(of_types
  SOURCES mesh_object.cpp point_cloud.cpp array_object.cpp mesh_build.cpp face_clean.cpp corner_topology.cpp halfedge_write.cpp mesh_info.cpp mesh_object_info.cpp
          mesh_normals.cpp mesh_encoding.cpp point_cloud_encoding.cpp point_cloud_radii.cpp thread_limit.cpp ${OF_SPLINE_SOURCES}
  LIBS of_core of_memory OpenMeshCore OpenMeshTools
  PRIVATE_LIBS TBB::tbb nanoflann::nanoflann)
add_subdirectory(volume)
# Skeletons and skeletal animation (issue 20); SLEEF for the vectorized sines and cosines of posing.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SLEEF REQUIRED IMPORTED_TARGET sleef)
target_sources(of_types PRIVATE skeleton.cpp skeleton_pose.cpp skeleton_binding.cpp skeleton_retarget.cpp skeleton_codec.cpp
                                skinning.cpp skin_weights.cpp batch_trig.cpp)
target_link_libraries(of_types PUBLIC glm::glm PRIVATE PkgConfig::SLEEF)
