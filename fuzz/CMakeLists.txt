# libFuzzer targets, one per file reader, and the seed-corpus builder
# (OF_BUILD_FUZZERS; clang, with ASan + UBSan for the whole build).
# scripts/run_checks.sh builds the corpora and runs each target.

# Coverage instrumentation only where the fuzzers run (core, types, the
# readers): the rest of the sanitizer build compiles faster without it.
foreach(lib of_core of_memory of_types of_file_common of_file_obj_io of_file_off_io of_file_ply_io of_file_stl_io of_file_om_io
            of_file_xyz_io)
  if(TARGET ${lib})
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endforeach()

foreach(reader obj off ply stl om xyz pts)
  set(lib of_file_${reader}_io)
  if(reader STREQUAL "pts")
    set(lib of_file_xyz_io)
  endif()
  if(TARGET ${lib})
    add_executable(fuzz_${reader} fuzz_${reader}.cpp)
    target_link_libraries(fuzz_${reader} PRIVATE ${lib} of_warnings)
    target_compile_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer)
    set_target_properties(fuzz_${reader} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  endif()
endforeach()

add_executable(of_make_seeds make_seeds.cpp)
target_link_libraries(of_make_seeds PRIVATE of_file_io of_warnings)
set_target_properties(of_make_seeds PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
