#pragma once
// The selectors of the types that ship with the core: each type's plug-in
// puts its selector in the type's TypeHooks::selector slot (the base layer
// does not know them).
#include <memory>

#include "openflipper/selection/selector.h"

namespace of::sel {

// TriangleMesh and PolyMesh: vertex, edge, halfedge and face, all standard metaphors.
std::shared_ptr<const Selector> triangle_mesh_selector();
std::shared_ptr<const Selector> poly_mesh_selector();
// PointCloud: point, with toggle, sphere and volume_lasso.
std::shared_ptr<const Selector> point_cloud_selector();

// Relative epsilon (times the bounding-box diagonal) by which visibility
// rays of the surface lasso start off the surface.
constexpr double kVisibilityEpsilon = 1e-4;

}  // namespace of::sel
