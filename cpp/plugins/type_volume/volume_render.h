#pragma once
// How a volume mesh is drawn: its GPU geometry (the parts of
// volume_draw.h in one soup, colors redone alone when only colors or the
// selection changed) and its scene-graph node, which draws the parts the
// view's modes ask for:
//   points                  the vertices
//   flat, smooth            the surface (boundary, and the cut cells' open faces)
//   cells_colored           the surface in the cells' colors (flat)
//   cells_shrunk            every kept cell shrunk about its centroid
//   wireframe, hidden_line  the outlines of the surface's faces (of the shrunk cells' with cells_shrunk)
// Cell colors and selections show in every fill mode; selected vertices also in the points mode.
#include <memory>

#include "openflipper/render/gpu_geometry.h"
#include "openflipper/scenegraph/node_factory.h"

namespace of::volume {

// The type's own draw modes, registered with the scene graph's table on first use.
DrawMode cells_shrunk_mode();
DrawMode cells_colored_mode();

std::shared_ptr<const GpuGeometryBuilder> volume_gpu();
std::shared_ptr<const NodeFactory> volume_node_factory();

}  // namespace of::volume
