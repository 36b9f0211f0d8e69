openflipper_add_library(of_core
  SOURCES errors.cpp update_type.cpp data_object.cpp type_registry.cpp file_format_registry.cpp
          logger.cpp array.cpp value.cpp progress.cpp function_registry.cpp event_bus.cpp script_log.cpp
          scene.cpp plugin_api.cpp plugin_interfaces.cpp plugin_manager.cpp job.cpp backup.cpp
  LIBS Threads::Threads ${CMAKE_DL_LIBS})
