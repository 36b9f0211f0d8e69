find_package(ZLIB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(xxhash REQUIRED IMPORTED_TARGET libxxhash)
openflipper_add_library(of_core
  SOURCES errors.cpp update_type.cpp data_object.cpp type_registry.cpp file_format_registry.cpp atomic_write.cpp array_slot_hash.cpp arrays_part.cpp
          logger.cpp text.cpp array.cpp array_codec.cpp value.cpp progress.cpp function_registry.cpp event_bus.cpp
          object_properties.cpp command.cpp command_script.cpp recorder.cpp replay.cpp scene.cpp
          plugin_api.cpp plugin_interfaces.cpp plugin_manager.cpp job.cpp backup.cpp input_event.cpp input_device.cpp
          finite_positions.cpp memory_budget.cpp data_lock.cpp
  LIBS Threads::Threads ${CMAKE_DL_LIBS} nlohmann_json::nlohmann_json  # json_fwd.hpp is in command.h
  PRIVATE_LIBS ZLIB::ZLIB PkgConfig::xxhash)
