# An openflipper C++ plug-in built outside the openflipper tree: one shared
# library named of_plugin_<name>.so, loaded from OPENFLIPPER_PLUGIN_PATH (or
# the package's plugins/ folder).
#
#   cmake -S examples/cpp_plugin -B build-lift -DOPENFLIPPER_ROOT=$PWD -DOPENFLIPPER_LIB_DIR=<package>/lib
#   cmake --build build-lift
#   OPENFLIPPER_PLUGIN_PATH=$PWD/build-lift python -c "import openflipper as of; print(of.plugins.names())"
#
# OPENFLIPPER_ROOT: an openflipper source tree (its cpp/ holds the headers as
# openflipper/...); OPENFLIPPER_LIB_DIR: the folder with libof_core.so (an
# installed package's openflipper/lib, or a build's pkg/openflipper/lib).
cmake_minimum_required(VERSION 3.20)
project(openflipper_plugin_lift CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(OPENFLIPPER_ROOT "" CACHE PATH "openflipper source tree")
set(OPENFLIPPER_LIB_DIR "" CACHE PATH "folder holding libof_core.so")
if(NOT EXISTS "${OPENFLIPPER_ROOT}/cpp/core/plugin_api.h")
  message(FATAL_ERROR "OPENFLIPPER_ROOT='${OPENFLIPPER_ROOT}' holds no cpp/core/plugin_api.h")
endif()
find_library(OF_CORE of_core PATHS "${OPENFLIPPER_LIB_DIR}" NO_DEFAULT_PATH REQUIRED)

# The headers include each other as "openflipper/core/...": expose cpp/ under that name.
set(headers "${CMAKE_BINARY_DIR}/include")
file(MAKE_DIRECTORY "${headers}")
file(CREATE_LINK "${OPENFLIPPER_ROOT}/cpp" "${headers}/openflipper" SYMBOLIC)

add_library(of_plugin_lift MODULE lift.cpp)
target_include_directories(of_plugin_lift PRIVATE "${headers}")
target_link_libraries(of_plugin_lift PRIVATE "${OF_CORE}")
target_compile_options(of_plugin_lift PRIVATE -Wall -Wextra -Wpedantic)
set_target_properties(of_plugin_lift PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
                      LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
