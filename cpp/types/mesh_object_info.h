#pragma once
// The numbers behind a mesh object's `m.info()`: the mesh as it is, so they
// agree with n_vertices and the points, plus what its load repaired.
//
// A pending mesh (pending_mesh.h) answers from its arrays when the build
// will keep them as they are (every vertex one consistently oriented fan);
// else the mesh is built first, since only the build knows the vertices it
// splits. Vertices, edges, faces, components, boundary loops, area, volume
// and genus are those of the mesh; the non-manifold counts are those of the
// file's connectivity (split copies mapped back to their file vertex),
// since a split vertex is manifold in the mesh but was not in the file.
#include "openflipper/types/mesh_info.h"
#include "openflipper/types/mesh_object.h"

namespace of {

MeshInfo mesh_object_info(const TriangleMeshObject& m);
MeshInfo mesh_object_info(const PolyMeshObject& m);

}  // namespace of
