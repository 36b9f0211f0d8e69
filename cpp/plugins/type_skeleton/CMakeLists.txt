openflipper_add_plugin(type_skeleton
  SOURCES plugin.cpp skeleton_shape.cpp skeleton_gpu.cpp skeleton_node.cpp skeleton_selector.cpp
  LIBS of_types of_scenegraph of_render of_selection)
