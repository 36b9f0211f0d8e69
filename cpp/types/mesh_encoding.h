#pragma once
// The recorder's hooks of TriangleMesh and PolyMesh (type_registry.h):
// encode / decode (the whole mesh as named arrays, bit for bit), the arrays
// Python writes through numpy views, assign_array and derive.
//
// Arrays: points (n, 3) float64, face_offsets (f + 1,) and face_indices
// int32 (CSR), vertex_normals (n, 3) and face_normals (f, 3) float64, and
// where the mesh has them: vertex_colors (n, 4) and face_colors (f, 4)
// float32, texcoords (n, 2) and corner_texcoords (corners, 2) float32, the
// selection masks selection.vertices / .edges / .halfedges / .faces (bool),
// feature.vertices / feature.edges (uint8) and source_index (int32).
// Views (and so writes that the recorder watches): points, the normals,
// the colors, texcoords and the four selection masks.
#include "openflipper/core/type_registry.h"

namespace of {

template <class Obj>
void set_mesh_recording_hooks(TypeHooks& hooks);  // Obj: TriangleMeshObject or PolyMeshObject

}  // namespace of
