# of_scenegraph: cameras, viewport layouts, scene graph nodes, render object
# descriptions. No OpenGL here.
openflipper_add_library(of_scenegraph
  SOURCES camera.cpp off_axis.cpp navigation.cpp draw_mode.cpp viewport.cpp node.cpp object_node.cpp mesh_node.cpp point_cloud_node.cpp geometry_node.cpp
  LIBS of_types glm::glm)
