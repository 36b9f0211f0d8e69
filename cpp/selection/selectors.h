#pragma once
// The selectors that ship with the selection module. The selection plug-in
// registers them (the base layer does not know them).
namespace of::sel {

// TriangleMesh and PolyMesh: vertex, edge, halfedge and face, all standard metaphors.
void register_mesh_selectors();
void unregister_mesh_selectors();
// PointCloud: point, with toggle, sphere and volume_lasso.
void register_point_cloud_selector();
void unregister_point_cloud_selector();

// Relative epsilon (times the bounding-box diagonal) by which visibility
// rays of the surface lasso start off the surface.
constexpr double kVisibilityEpsilon = 1e-4;

}  // namespace of::sel
