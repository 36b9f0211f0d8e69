#pragma once
// Conversions between MeshArrays (flat arrays from readers and numpy) and
// the OpenMesh-backed mesh objects.
#include <memory>
#include <optional>
#include <string>

#include "openflipper/types/mesh_arrays.h"
#include "openflipper/types/mesh_object.h"
#include "openflipper/types/pending_mesh.h"

namespace of {

struct BuildReport {
    size_t duplicated_vertices = 0;  // added to keep the mesh manifold (non-manifold input)
    size_t skipped_faces = 0;        // degenerate: fewer than 3 distinct vertices
};

// A TriangleMesh when every face is a triangle or force_triangles is set
// (polygons are fan-triangulated), else a PolyMesh. Indices must be valid
// (< n_vertices): throws InvalidInput otherwise.
std::unique_ptr<DataObject> build_mesh(const MeshArrays& a, bool force_triangles = false, BuildReport* report = nullptr);
std::unique_ptr<TriangleMeshObject> build_triangle_mesh(const MeshArrays& a, BuildReport* report = nullptr);
std::unique_ptr<PolyMeshObject> build_poly_mesh(const MeshArrays& a, BuildReport* report = nullptr);

// A pending TriangleMesh or PolyMesh (as build_mesh chooses) that keeps
// the arrays and builds on first use; validates them now (InvalidInput).
// path and plugin name the source in the build's warnings. known: the
// faces' facts when the reader found them while parsing (saves a pass).
std::unique_ptr<DataObject> make_pending_mesh(MeshArrays&& a, bool force_triangles, std::string path, std::string plugin,
                                              const std::optional<FaceFacts>& known = std::nullopt);
// For MeshObject: the faces the mesh will have (cleaned once, kept in p),
// and the build itself, into obj's empty mesh.
const CleanFaces& pending_faces(PendingMesh& p);
void build_pending_mesh(TriangleMeshObject& obj, PendingMesh& p, BuildReport* report);
void build_pending_mesh(PolyMeshObject& obj, PendingMesh& p, BuildReport* report);

// The object's mesh as arrays (positions, faces, and the attributes it has).
MeshArrays to_arrays(const TriangleMeshObject& m);
MeshArrays to_arrays(const PolyMeshObject& m);
// Faces with vertices mapped to their source-file index (undoing splits of
// non-manifold vertices), for topology statistics that match the file.
MeshArrays to_source_arrays(const TriangleMeshObject& m);
MeshArrays to_source_arrays(const PolyMeshObject& m);
// Only the points and faces of to_source_arrays (what mesh_info reads);
// a pending mesh answers from its arrays without building.
MeshArrays to_source_geometry(const TriangleMeshObject& m);
MeshArrays to_source_geometry(const PolyMeshObject& m);

}  // namespace of
