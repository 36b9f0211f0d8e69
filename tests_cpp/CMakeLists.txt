# One GoogleTest file per module (<module>_test.cpp), each its own executable;
# ctest runs them in parallel.
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
set(OF_TEST_LIBS of_types)
foreach(module scenegraph render selection)
  if(TARGET of_${module})
    list(APPEND OF_TEST_LIBS of_${module})
  endif()
endforeach()

# Deliberately broken plug-ins for the plug-in manager tests.
add_subdirectory(plugins)

foreach(src ${test_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE ${OF_TEST_LIBS} GTest::gtest_main of_warnings)
  if(TARGET of_file_common)
    target_link_libraries(${name} PRIVATE of_file_common)
  endif()
  if(name STREQUAL "volume_test")
    find_package(TBB REQUIRED)
    target_link_libraries(${name} PRIVATE of_volume TBB::tbb)
  endif()
  if(name STREQUAL "stl_weld_test" AND TARGET of_file_stl_io)
    target_link_libraries(${name} PRIVATE of_file_stl_io)  # the weld is inside the STL plug-in
  endif()
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/cpp/plugins)
  target_compile_definitions(${name} PRIVATE
    OF_PLUGIN_BUILD_DIR="${OF_BUILD_PKG}/plugins"
    OF_TEST_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/plugins"
    OF_DATA_DIR="${CMAKE_SOURCE_DIR}/../shared/data")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
endforeach()
