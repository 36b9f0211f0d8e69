cmake_minimum_required(VERSION 3.20)
project(openflipper VERSION 0.1.0 LANGUAGES C CXX)

# One build for the core libraries, the C++ plug-ins, the Python module and the tests.
option(OF_BUILD_TESTS "Build the GoogleTest suites" ON)
option(OF_BUILD_APP "Build the Qt 6 desktop app when Qt 6 is found" ON)
option(OF_BUILD_PYTHON "Build the pybind11 module openflipper._core" ON)
option(OF_WERROR "Treat warnings as errors" ON)
option(OF_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(OF_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang; implies OF_SANITIZE)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Where things land inside the Python package (wheel root = site-packages).
set(OF_PKG_DIR openflipper)
set(OF_LIB_DIR ${OF_PKG_DIR}/lib)
set(OF_PLUGIN_DIR ${OF_PKG_DIR}/plugins)
# In the build tree everything sits in one folder layout mirroring the package.
set(OF_BUILD_PKG ${CMAKE_BINARY_DIR}/pkg/openflipper)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${OF_BUILD_PKG}/lib)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_library(of_warnings INTERFACE)
target_compile_options(of_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 reports false -Wrestrict positives inside libstdc++'s string
  # concatenation at -O2/-O3 (GCC bug 105329).
  target_compile_options(of_warnings INTERFACE -Wno-restrict)
endif()
if(OF_WERROR)
  target_compile_options(of_warnings INTERFACE -Werror)
endif()
if(OF_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "OF_BUILD_FUZZERS needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(OF_SANITIZE ON)  # fuzz/ adds libFuzzer's coverage to the libraries it fuzzes
endif()
if(OF_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # With sanitizers GCC reports false -Wmaybe-uninitialized inside OpenMesh's headers.
    target_compile_options(of_warnings INTERFACE -Wno-maybe-uninitialized)
  endif()
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Threads REQUIRED)
find_package(OpenMesh REQUIRED)
find_package(glm REQUIRED)
find_package(meshoptimizer REQUIRED)

# Sources include each other by full path ("openflipper/core/scene.h"):
# the build tree gets an include folder whose openflipper/ points at cpp/.
set(OF_INCLUDE_DIR ${CMAKE_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${OF_INCLUDE_DIR})
file(CREATE_LINK ${CMAKE_SOURCE_DIR}/cpp ${OF_INCLUDE_DIR}/openflipper SYMBOLIC)

include(cmake/openflipper_plugin.cmake)

add_subdirectory(cpp)

# Python plug-ins and the package's data ship inside the package.
install(DIRECTORY plugins_py/ DESTINATION ${OF_PKG_DIR}/plugins_py
        FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)

if(OF_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests_cpp)
endif()

if(OF_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

if(OF_BUILD_APP AND EXISTS ${CMAKE_SOURCE_DIR}/app/CMakeLists.txt)
  find_package(Qt6 COMPONENTS Widgets OpenGLWidgets QUIET)
  if(Qt6_FOUND)
    add_subdirectory(app)
  endif()
endif()
