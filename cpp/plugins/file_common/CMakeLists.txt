# Shared reader/writer utilities for the file plug-ins (static, linked into each).
add_library(of_file_common STATIC
  input_file.cpp location.cpp text_encoding.cpp mesh_result.cpp output_file.cpp mesh_export.cpp)
set_target_properties(of_file_common PROPERTIES POSITION_INDEPENDENT_CODE ON)
find_package(TBB REQUIRED)
target_link_libraries(of_file_common PUBLIC of_types TBB::tbb PRIVATE of_warnings)  # TBB: InputFile reads in parallel

# All format readers/writers as plain functions, for tests and tools that
# call them without loading the plug-ins.
add_library(of_file_io INTERFACE)
target_link_libraries(of_file_io INTERFACE of_file_obj_io of_file_off_io of_file_ply_io of_file_stl_io of_file_om_io of_file_xyz_io of_file_bvh_io)
