add_library(of_file_stl_io STATIC stl_reader.cpp stl_weld.cpp stl_writer.cpp)
set_target_properties(of_file_stl_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(of_file_stl_io PUBLIC of_file_common PRIVATE of_warnings)
openflipper_add_plugin(file_stl SOURCES plugin.cpp LIBS of_file_stl_io)
