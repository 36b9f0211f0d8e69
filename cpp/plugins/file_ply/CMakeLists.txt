add_library(of_file_ply_io STATIC ply_header.cpp ply_elements.cpp ply_ascii.cpp ply_binary.cpp ply_reader.cpp ply_writer.cpp)
set_target_properties(of_file_ply_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(of_file_ply_io PUBLIC of_file_common PRIVATE of_warnings)
openflipper_add_plugin(file_ply SOURCES plugin.cpp LIBS of_file_ply_io)
