#pragma once
// Helpers shared by the algorithm plug-ins (decimater, smoother, ...):
// argument checks with clear messages and the undoable "work on a clone,
// swap in at the end" pattern. Header-only: each plug-in is its own library.
#include <cstdint>
#include <string>
#include <vector>

#include "openflipper/core/backup.h"
#include "openflipper/core/errors.h"
#include "openflipper/core/function_registry.h"
#include "openflipper/core/scene.h"
#include "openflipper/types/mesh_normals.h"
#include "openflipper/types/mesh_object.h"

namespace of::algo {

// The triangle mesh passed as `param`; throws InvalidInput for other types.
inline TriangleMeshObject& triangle_mesh_arg(FunctionCall& c, const std::string& fn, const std::string& param = "obj") {
    DataObject& o = c.get_object(param);
    auto* m = as_triangle_mesh(&o);
    if (!m)
        throw InvalidInput(fn + ": '" + param + "' must be a TriangleMesh, got a " + o.type_name() +
                           (o.type_name() == "PolyMesh" ? " (triangulate it first)" : ""));
    return *m;
}

// Calls fn(TriangleMeshObject&) or fn(PolyMeshObject&) for the mesh passed
// as `param`; throws InvalidInput for other types.
template <class F>
decltype(auto) visit_mesh_arg(FunctionCall& c, const std::string& fn_name, const std::string& param, F&& fn) {
    DataObject& o = c.get_object(param);
    if (auto* t = as_triangle_mesh(&o)) return fn(*t);
    if (auto* p = as_poly_mesh(&o)) return fn(*p);
    throw InvalidInput(fn_name + ": '" + param + "' must be a TriangleMesh or PolyMesh, got a " + o.type_name());
}

// Runs fn(work_mesh_object) on a clone of obj; on success records obj for
// undo, copies the result in and announces `update`. On an exception
// (InvalidInput, Cancelled...) obj is untouched.
template <class MeshObj, class F>
void modify(FunctionCall& c, MeshObj& obj, const std::string& description, UpdateType update, F&& fn) {
    c.scene.backups().apply(obj, description, update, [&](DataObject& work) { fn(static_cast<MeshObj&>(work)); });
}

// Number of selected vertices (uint8 selection mask).
template <class MeshObj>
size_t selected_vertex_count(const MeshObj& obj) {
    size_t n = 0;
    for (auto vh : obj.mesh().vertices()) n += obj.mesh().property(obj.vertex_selection(), vh) != 0;
    return n;
}

// What `selection_only=True` works on, the same for every algorithm: the
// selected faces or, when no face is selected, the faces whose vertices are
// all selected (`faces`); and the vertices the algorithm may move or remove
// (`vertices`): with a face selection those all of whose faces are selected,
// with a vertex selection the selected vertices. So a vertex outside the
// selection keeps its position and a face that is not selected (no vertex
// of which is selected) stays as it is. Indexed by handle index.
struct SelectedRegion {
    std::vector<uint8_t> faces, vertices;
    bool by_faces = false;  // the face selection defined it
};

// Throws InvalidInput when neither a face nor a vertex is selected.
template <class MeshObj>
SelectedRegion selected_region(const MeshObj& obj, const std::string& fn) {
    const auto& mesh = obj.mesh();
    SelectedRegion r;
    r.faces.assign(mesh.n_faces(), 0);
    r.vertices.assign(mesh.n_vertices(), 0);
    for (auto f : mesh.faces())
        if (mesh.property(obj.face_selection(), f)) r.faces[size_t(f.idx())] = 1, r.by_faces = true;
    if (r.by_faces) {
        for (auto v : mesh.vertices()) {
            bool all = !mesh.is_isolated(v);
            for (auto f : mesh.vf_range(v)) all = all && r.faces[size_t(f.idx())];
            r.vertices[size_t(v.idx())] = all;
        }
        return r;
    }
    for (auto v : mesh.vertices()) r.vertices[size_t(v.idx())] = mesh.property(obj.vertex_selection(), v) != 0;
    if (selected_vertex_count(obj) == 0) throw InvalidInput(fn + ": selection_only=True but no face or vertex is selected");
    for (auto f : mesh.faces()) {
        bool all = true;
        for (auto v : mesh.fv_range(f)) all = all && r.vertices[size_t(v.idx())];
        r.faces[size_t(f.idx())] = all;
    }
    return r;
}

// Updates normals after a change; after topology changes garbage-collects
// and resets the per-vertex source index (0: each vertex is its own source).
template <class MeshObj>
void finish(MeshObj& obj, bool topology_changed) {
    auto& mesh = obj.mesh();
    if (topology_changed) {
        mesh.garbage_collection();
        for (auto vh : mesh.vertices()) mesh.property(obj.vertex_source_index(), vh) = 0;
    }
    update_normals_parallel(mesh);
}

}  // namespace of::algo
