#pragma once
// The vertex map of a mesh extracted from another object (the boundary of
// a volume mesh): for each vertex, the index of the vertex it came from.
// Kept as a named OpenMesh vertex property, so it follows the mesh through
// copies, undo and garbage collection.
#include <cstdint>
#include <optional>
#include <vector>

#include "openflipper/types/mesh_object.h"

namespace of {

inline constexpr const char* kVertexMapProperty = "of:vertex_map";

// Sets the map of obj's mesh from a map of the arrays it was built from
// (source_map[i]: the origin of array vertex i); vertices the build split
// off take their source vertex's origin.
template <class Obj>
void set_mesh_vertex_map(Obj& obj, const std::vector<int32_t>& source_map) {
    auto& mesh = obj.mesh();
    OpenMesh::VPropHandleT<int> h;
    if (!mesh.get_property_handle(h, kVertexMapProperty)) mesh.add_property(h, kVertexMapProperty);
    for (auto vh : mesh.vertices()) {
        const int split_from = mesh.property(obj.vertex_source_index(), vh);
        const size_t src = split_from > 0 ? size_t(split_from - 1) : size_t(vh.idx());
        mesh.property(h, vh) = src < source_map.size() ? source_map[src] : -1;
    }
}

// The map of obj's mesh, or nothing when it has none.
template <class Obj>
std::optional<std::vector<int32_t>> mesh_vertex_map(const Obj& obj) {
    const auto& mesh = obj.mesh();
    OpenMesh::VPropHandleT<int> h;
    if (!mesh.get_property_handle(h, kVertexMapProperty)) return std::nullopt;
    std::vector<int32_t> out(mesh.n_vertices());
    for (auto vh : mesh.vertices()) out[size_t(vh.idx())] = mesh.property(h, vh);
    return out;
}

}  // namespace of
