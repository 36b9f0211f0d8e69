# SpaceNavigator and other 3Dconnexion devices through libspnav (Debian: libspnav-dev).
find_path(SPNAV_INCLUDE_DIR spnav.h)
find_library(SPNAV_LIBRARY spnav)
if(NOT SPNAV_INCLUDE_DIR OR NOT SPNAV_LIBRARY)
  message(WARNING "libspnav not found (Debian: libspnav-dev): the spacenav device kind is not built")
  return()
endif()
openflipper_add_plugin(device_spacenav SOURCES plugin.cpp spacenav_driver.cpp LIBS of_core ${SPNAV_LIBRARY})
target_include_directories(of_plugin_device_spacenav PRIVATE ${SPNAV_INCLUDE_DIR})
