# Module libraries, in dependency order: core <- types <- scenegraph <- render, types <- selection.
foreach(module core types scenegraph render selection)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()

# Every folder under plugins/ with a CMakeLists.txt is one C++ plug-in.
file(GLOB plugin_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plugins/*)
foreach(dir ${plugin_dirs})
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

if(OF_BUILD_PYTHON)
  add_subdirectory(bindings)
endif()
