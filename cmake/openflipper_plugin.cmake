# openflipper_add_plugin(NAME SOURCES... [LIBS ...])
# A C++ plug-in is one shared library, named of_plugin_<NAME>, placed in the
# package's plugins/ folder so the plug-in manager finds it without any
# environment variable.
function(openflipper_add_plugin name)
  cmake_parse_arguments(P "" "" "SOURCES;LIBS" ${ARGN})
  set(target of_plugin_${name})
  add_library(${target} MODULE ${P_SOURCES})
  target_link_libraries(${target} PRIVATE of_warnings ${P_LIBS})
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    LIBRARY_OUTPUT_DIRECTORY ${OF_BUILD_PKG}/plugins
    CXX_VISIBILITY_PRESET hidden
    BUILD_RPATH "$ORIGIN/../lib"
    INSTALL_RPATH "$ORIGIN/../lib")
  install(TARGETS ${target} LIBRARY DESTINATION ${OF_PLUGIN_DIR})
endfunction()

# openflipper_add_library(NAME SOURCES... [LIBS ...]) : a core module library.
function(openflipper_add_library name)
  cmake_parse_arguments(P "" "" "SOURCES;LIBS;PRIVATE_LIBS" ${ARGN})
  add_library(${name} SHARED ${P_SOURCES})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${OF_INCLUDE_DIR}>)
  target_link_libraries(${name} PUBLIC ${P_LIBS} PRIVATE of_warnings ${P_PRIVATE_LIBS})
  set_target_properties(${name} PROPERTIES BUILD_RPATH "$ORIGIN" INSTALL_RPATH "$ORIGIN")
  install(TARGETS ${name} LIBRARY DESTINATION ${OF_LIB_DIR})
endfunction()
