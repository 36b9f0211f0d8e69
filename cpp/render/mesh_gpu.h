#pragma once
// GPU geometry of TriangleMesh and PolyMesh objects (their TypeHooks::gpu):
// triangles (polygons as fans) in an order optimized for the vertex cache
// and overdraw (meshoptimizer), edges, positions, area-weighted vertex
// normals, vertex and face colors, per-triangle selection bytes, texture
// coordinates (vertices split at texture seams when the mesh keeps them
// per halfedge).
#include <memory>

#include "openflipper/render/gpu_geometry.h"

namespace of {

std::shared_ptr<const GpuGeometryBuilder> triangle_mesh_gpu();
std::shared_ptr<const GpuGeometryBuilder> poly_mesh_gpu();

}  // namespace of
