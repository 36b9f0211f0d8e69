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

// A TriangleMesh when every face is a triangle or force_triangles is set
// (polygons are fan-triangulated), else a PolyMesh. Indices must be valid
// (< n_vertices): throws InvalidInput otherwise. Faces are cleaned as
// face_clean.h says; repairs (when given) counts what the build changed.
std::unique_ptr<DataObject> build_mesh(const MeshArrays& a, bool force_triangles = false, LoadRepairs* repairs = nullptr);
std::unique_ptr<TriangleMeshObject> build_triangle_mesh(const MeshArrays& a, LoadRepairs* repairs = nullptr);
std::unique_ptr<PolyMeshObject> build_poly_mesh(const MeshArrays& a, LoadRepairs* repairs = nullptr);

// A pending TriangleMesh or PolyMesh (as build_mesh chooses) that keeps
// the arrays and builds on first use; validates them now (InvalidInput).
// path and plugin name the source in the build's warnings. known: the
// faces' facts when the reader found them while parsing (saves a pass).
// by_reader: what the reader repaired already (faces it dropped).
std::unique_ptr<DataObject> make_pending_mesh(MeshArrays&& a, bool force_triangles, std::string path, std::string plugin,
                                              const std::optional<FaceFacts>& known = std::nullopt,
                                              const LoadRepairs& by_reader = {});
// For MeshObject: the faces the mesh will have (cleaned once, kept in p,
// their repairs counted in p.repairs), and the build itself, into obj's
// empty mesh; *repairs gets all of the load's repairs.
const CleanFaces& pending_faces(PendingMesh& p);
void build_pending_mesh(TriangleMeshObject& obj, PendingMesh& p, LoadRepairs* repairs);
void build_pending_mesh(PolyMeshObject& obj, PendingMesh& p, LoadRepairs* repairs);

// The object's mesh as arrays (positions, faces, and the attributes it has).
MeshArrays to_arrays(const TriangleMeshObject& m);
MeshArrays to_arrays(const PolyMeshObject& m);
// Faces with vertices mapped to their source-file index (undoing splits of
// non-manifold vertices), for topology statistics that match the file.
MeshArrays to_source_arrays(const TriangleMeshObject& m);
MeshArrays to_source_arrays(const PolyMeshObject& m);
// Only the points and faces of to_arrays and to_source_arrays (what
// mesh_info reads); a pending mesh answers from its arrays without
// building: the file's points and the cleaned faces.
MeshArrays to_geometry(const TriangleMeshObject& m);
MeshArrays to_geometry(const PolyMeshObject& m);
MeshArrays to_source_geometry(const TriangleMeshObject& m);
MeshArrays to_source_geometry(const PolyMeshObject& m);

}  // namespace of
