add_library(of_file_om_io STATIC om_reader.cpp om_chunks.cpp om_writer.cpp)
set_target_properties(of_file_om_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(of_file_om_io PUBLIC of_file_common PRIVATE of_warnings)
openflipper_add_plugin(file_om SOURCES plugin.cpp LIBS of_file_om_io)
