# The Qt 6 desktop app: the Python extension openflipper._app (main window,
# viewports on the shared renderer, object list, toolboxes, selection
# toolbar, console, script editor, log, panels scripts load from .ui files) and the launcher openflipper-app,
# which embeds the interpreter and runs openflipper.app.main().
# Everything the app needs, or it is left out with a note (the rest still builds).
find_package(Qt6 COMPONENTS Widgets OpenGL OpenGLWidgets Test UiTools QUIET)
if(NOT (Qt6Widgets_FOUND AND Qt6OpenGL_FOUND AND Qt6OpenGLWidgets_FOUND AND Qt6Test_FOUND AND Qt6UiTools_FOUND))
  message(STATUS "desktop app left out: Qt 6 Widgets, OpenGL, OpenGLWidgets, Test and UiTools are needed (Debian: qt6-base-dev qt6-tools-dev)")
  return()
endif()
if(NOT OF_BUILD_PYTHON OR NOT TARGET of_render OR NOT TARGET of_selection)
  message(STATUS "desktop app left out: it needs the Python module and the render and selection modules")
  return()
endif()
find_package(Python REQUIRED COMPONENTS Interpreter Development.Module OPTIONAL_COMPONENTS Development.Embed)
if(NOT pybind11_DIR)
  execute_process(COMMAND ${Python_EXECUTABLE} -m pybind11 --cmakedir
                  OUTPUT_VARIABLE pybind11_DIR OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()
find_package(pybind11 CONFIG REQUIRED)

set(CMAKE_AUTOMOC ON)
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM app_sources ${CMAKE_CURRENT_SOURCE_DIR}/launcher.cpp)

# NO_EXTRAS: no LTO (nothing to gain for GUI code; GCC 12 reports false
# -Wstringop-overflow positives in libstdc++ at LTO link time).
pybind11_add_module(_app MODULE NO_EXTRAS ${app_sources})
target_link_libraries(_app PRIVATE of_render of_selection of_types of_warnings
                      Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Test Qt6::UiTools)
# Python's headers use `slots`; Qt's keywords stay off (Q_SLOTS, Q_SIGNALS, Q_EMIT).
target_compile_definitions(_app PRIVATE QT_NO_KEYWORDS)
set_target_properties(_app PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${OF_BUILD_PKG}
  BUILD_RPATH "$ORIGIN/lib"
  INSTALL_RPATH "$ORIGIN/lib")
install(TARGETS _app LIBRARY DESTINATION ${OF_PKG_DIR})

if(TARGET Python::Python)
  add_executable(openflipper-app launcher.cpp)
  target_link_libraries(openflipper-app PRIVATE pybind11::embed of_warnings)
  target_compile_definitions(openflipper-app PRIVATE OF_CONFIGURED_PYTHON="${Python_EXECUTABLE}")
  # libpython is found where CMake found it, in the build tree and installed.
  set_target_properties(openflipper-app PROPERTIES INSTALL_RPATH "${Python_LIBRARY_DIRS}")
  # pip install . (scikit-build-core): into the environment's bin/, beside the openflipper script.
  if(DEFINED SKBUILD_SCRIPTS_DIR)
    install(TARGETS openflipper-app RUNTIME DESTINATION ${SKBUILD_SCRIPTS_DIR})
  else()
    install(TARGETS openflipper-app RUNTIME DESTINATION bin)
  endif()
else()
  message(STATUS "openflipper-app: no embeddable libpython found; only openflipper._app (`openflipper app`) is built")
endif()
