# of_render: render objects, sorting, shader generator/cache, GPU buffer
# cache, renderer base and registries, views, PNG I/O. No GL linked here:
# libof_render_gl (the OpenGL backend + EGL context, through libepoxy) is
# dlopen'ed on the first render, so `import openflipper` loads no GL.
find_package(PNG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)

openflipper_add_library(of_render
  SOURCES mock_backend.cpp sort_key.cpp shader_gen.cpp shader_cache.cpp gpu_cache.cpp mesh_gpu.cpp index_order.cpp point_cloud_gpu.cpp array_gpu.cpp seam_split.cpp
          renderer.cpp basic_renderer.cpp context.cpp view.cpp png_io.cpp pass_targets.cpp stereo.cpp
  LIBS of_scenegraph
  PRIVATE_LIBS meshoptimizer::meshoptimizer PNG::PNG ${CMAKE_DL_LIBS})

add_library(of_render_gl MODULE gl_backend.cpp)
target_link_libraries(of_render_gl PRIVATE of_render of_warnings PkgConfig::EPOXY)
set_target_properties(of_render_gl PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_LIBRARY_OUTPUT_DIRECTORY}
  BUILD_RPATH "$ORIGIN" INSTALL_RPATH "$ORIGIN")
install(TARGETS of_render_gl LIBRARY DESTINATION ${OF_LIB_DIR})
