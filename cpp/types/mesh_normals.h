#pragma once
// OpenMesh's update_normals() (face normals, then vertex normals where the
// mesh has them), run in parallel: each face and vertex is computed by
// OpenMesh's own calc_face_normal / calc_vertex_normal, so the results are
// bit for bit those of the serial call.
#include "openflipper/types/mesh_traits.h"

namespace of {

void update_normals_parallel(TriMesh& mesh);
void update_normals_parallel(PolyMesh& mesh);

}  // namespace of
