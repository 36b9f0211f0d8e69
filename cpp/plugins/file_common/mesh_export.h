#pragma once
// What the mesh writers write: the object's positions, faces and colors as
// MeshArrays. Normals are not written for meshes (they are derived data and
// recomputed on load); point clouds keep theirs.
#include "openflipper/core/data_object.h"
#include "openflipper/types/mesh_arrays.h"

namespace of::io {

// Arrays of a TriangleMesh or PolyMesh (vertex normals dropped unless
// keep_normals). Throws InvalidInput for other object types.
MeshArrays export_mesh_arrays(const DataObject& obj, bool keep_normals = false);

}  // namespace of::io
