# Module libraries, in dependency order: core <- types <- scenegraph <- render, types <- selection;
# memory (big-array memory) stands alone, used by types and the file readers.
# OF_SKIP_MODULES (a ;-list, for development builds) leaves modules out.
set(OF_SKIP_MODULES "" CACHE STRING "modules and plug-ins to leave out of this build")
foreach(module core memory types scenegraph render selection)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt AND NOT module IN_LIST OF_SKIP_MODULES)
    add_subdirectory(${module})
  endif()
endforeach()

# Every folder under plugins/ with a CMakeLists.txt is one C++ plug-in.
file(GLOB plugin_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plugins/*)
foreach(dir ${plugin_dirs})
  get_filename_component(plugin_name ${dir} NAME)
  if(EXISTS ${dir}/CMakeLists.txt AND NOT plugin_name IN_LIST OF_SKIP_MODULES)
    add_subdirectory(${dir})
  endif()
endforeach()

if(OF_BUILD_PYTHON)
  add_subdirectory(bindings)
endif()
