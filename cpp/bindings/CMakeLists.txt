# The pybind11 module openflipper._core: one file per C++ module.
find_package(Python REQUIRED COMPONENTS Interpreter Development.Module)
if(NOT pybind11_DIR)
  # pybind11 comes from PyPI (the venv or the build environment).
  execute_process(COMMAND ${Python_EXECUTABLE} -m pybind11 --cmakedir
                  OUTPUT_VARIABLE pybind11_DIR OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()
find_package(pybind11 CONFIG REQUIRED)

file(GLOB binding_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pybind11_add_module(_core MODULE ${binding_sources})
target_link_libraries(_core PRIVATE of_types of_volume of_warnings)
foreach(module scenegraph render selection)
  if(TARGET of_${module})
    target_link_libraries(_core PRIVATE of_${module})
    target_compile_definitions(_core PRIVATE OF_HAVE_${module})
  endif()
endforeach()
set_target_properties(_core PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${OF_BUILD_PKG}
  BUILD_RPATH "$ORIGIN/lib"
  INSTALL_RPATH "$ORIGIN/lib")
install(TARGETS _core LIBRARY DESTINATION ${OF_PKG_DIR})

# Type stubs (_core.pyi) generated from the built module by pybind11-stubgen
# when it is installed in the build environment (it is in the dev venv). Not
# in a sanitizer build: its module loads only with the runtime preloaded, and
# the stubs are the same as a plain build's.
execute_process(COMMAND ${Python_EXECUTABLE} -c "import pybind11_stubgen"
                RESULT_VARIABLE OF_NO_STUBGEN OUTPUT_QUIET ERROR_QUIET)
if(OF_NO_STUBGEN EQUAL 0 AND NOT OF_SANITIZE)
  add_custom_command(TARGET _core POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${OF_BUILD_PKG}
            ${Python_EXECUTABLE} -m pybind11_stubgen _core -o ${CMAKE_CURRENT_BINARY_DIR}/stubs --ignore-all-errors
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_BINARY_DIR}/stubs/_core.pyi ${OF_BUILD_PKG}/_core.pyi
    COMMENT "Generating _core.pyi" VERBATIM)
  install(FILES ${OF_BUILD_PKG}/_core.pyi DESTINATION ${OF_PKG_DIR})
endif()
