#include "openflipper/types/mesh_object_info.h"

#include <algorithm>

#include "openflipper/types/mesh_build.h"

namespace of {

namespace {

bool holds_as_is(const MeshInfo& i) { return i.non_manifold_vertices == 0 && i.non_manifold_edges == 0; }

template <class Obj>
MeshInfo info_of(const Obj& obj) {
    if (!obj.is_built()) {  // the file's points and cleaned faces (or the mesh, if a build came first)
        MeshInfo i = compute_mesh_info(to_geometry(obj));
        i.load_repairs = obj.load_repairs();
        if (holds_as_is(i) && i.load_repairs.split_vertices == 0) return i;
    }
    const auto& mesh = obj.mesh();  // builds a pending mesh
    MeshInfo i = compute_mesh_info(to_geometry(obj));
    const auto& source = mesh.property(obj.vertex_source_index()).data_vector();
    if (std::any_of(source.begin(), source.end(), [](int s) { return s != 0; })) {
        const MeshInfo f = compute_mesh_info(to_source_geometry(obj));
        i.non_manifold_edges = f.non_manifold_edges;
        i.non_manifold_vertices = f.non_manifold_vertices;
    }
    i.load_repairs = obj.load_repairs();
    return i;
}

}  // namespace

MeshInfo mesh_object_info(const TriangleMeshObject& m) { return info_of(m); }
MeshInfo mesh_object_info(const PolyMeshObject& m) { return info_of(m); }

}  // namespace of
