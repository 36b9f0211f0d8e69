# Test plug-ins: one good, and one for each way a plug-in can fail to load.
# They are built into this folder (not the package's plugins/), so only the
# tests load them.
function(test_plugin name src dir)
  add_library(${name} MODULE ${src})
  target_link_libraries(${name} PRIVATE of_core)
  set_target_properties(${name} PROPERTIES PREFIX "" OUTPUT_NAME ${ARGN}
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${dir}
    BUILD_RPATH "${OF_BUILD_PKG}/lib")
endfunction()
test_plugin(test_plugin_good good_plugin.cpp good of_plugin_echo)
test_plugin(test_plugin_good_dup good_plugin.cpp dup of_plugin_echo)
test_plugin(test_plugin_bad_abi bad_abi_plugin.cpp broken of_plugin_bad_abi)
test_plugin(test_plugin_throws throwing_plugin.cpp broken of_plugin_throws)
test_plugin(test_plugin_no_init no_init_plugin.cpp broken of_plugin_no_init)
test_plugin(test_plugin_unresolved unresolved_plugin.cpp broken of_plugin_unresolved)
test_plugin(test_plugin_mislabeled mislabeled_plugin.cpp mislabeled of_plugin_mislabeled)
