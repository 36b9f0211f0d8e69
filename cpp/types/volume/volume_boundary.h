#pragma once
// The boundary surface of a volume mesh: every free half-face (no cell on
// its side, one on the other; its normal points out of the volume), in
// face order. Vertices are numbered afresh,
// ascending with the volume's own numbering; vertex_map[i] is the volume
// vertex of surface vertex i, halffaces[f] the half-face surface face f
// came from (quads split into two triangles share theirs).
#include <cstdint>
#include <memory>
#include <vector>

#include "openflipper/core/data_object.h"
#include "openflipper/types/mesh_arrays.h"
#include "openflipper/types/volume/volume_mesh.h"

namespace of::volume {

struct BoundarySurface {
    MeshArrays arrays;             // points and face loops of the surface
    std::vector<int32_t> vertex_map;  // surface vertex -> volume vertex
    std::vector<int32_t> halffaces;   // surface face -> volume half-face
};

// triangulate: split polygons into triangle fans (from each face's first vertex).
BoundarySurface extract_boundary(const VolumeMeshObject& vm, bool triangulate = false);

// The boundary as a scene object: a TriangleMesh when every face is a
// triangle (or triangulate), else a PolyMesh, its vertex map attached
// (mesh_vertex_map). Named "<vm's name> boundary".
std::unique_ptr<DataObject> boundary_mesh(const VolumeMeshObject& vm, bool triangulate = false);

// Boundary area (sum of the boundary faces' areas, polygons fan-split).
double boundary_area(const VolumeMeshObject& vm);

}  // namespace of::volume
