# Shared parts of the volume-mesh file plug-ins (static, linked into each):
# parallel number blocks, parallel row writing, the reader's last step.
find_package(TBB REQUIRED)
add_library(of_file_volume_common STATIC number_block.cpp volume_result.cpp volume_export.cpp)
set_target_properties(of_file_volume_common PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(of_file_volume_common PUBLIC of_file_common of_volume PRIVATE of_warnings TBB::tbb)
