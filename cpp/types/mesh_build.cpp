#include "openflipper/types/mesh_build.h"

#include <OpenMesh/Core/System/omstream.hh>

#include <algorithm>

#include "openflipper/core/errors.h"

namespace of {

namespace {

// Face corners with consecutive repeats (and a closing repeat) removed.
void clean_face(const uint32_t* idx, size_t n, std::vector<uint32_t>& out) {
    out.clear();
    for (size_t i = 0; i < n; ++i)
        if (out.empty() || out.back() != idx[i]) out.push_back(idx[i]);
    while (out.size() > 1 && out.front() == out.back()) out.pop_back();
}

bool has_repeats(std::vector<uint32_t> v) {
    std::sort(v.begin(), v.end());
    return std::adjacent_find(v.begin(), v.end()) != v.end();
}

template <class Obj>
void fill(Obj& obj, const MeshArrays& a, bool triangulate, BuildReport* report) {
    auto& mesh = obj.mesh();
    const size_t nv = a.n_vertices();
    for (uint32_t i : a.face_indices)
        if (i >= nv)
            throw InvalidInput("face index " + std::to_string(i) + " out of range (the mesh has " + std::to_string(nv) + " vertices)");
    omerr().disable();  // failed add_face is handled below, not printed
    mesh.reserve(nv, a.face_indices.size(), a.n_faces());
    for (size_t v = 0; v < nv; ++v) {
        auto vh = mesh.add_vertex(typename Obj::Mesh::Point(a.points[3 * v], a.points[3 * v + 1], a.points[3 * v + 2]));
        mesh.property(obj.vertex_source_index(), vh) = int(v);
    }
    if (!a.vertex_normals.empty())
        for (size_t v = 0; v < nv; ++v)
            mesh.set_normal(OpenMesh::VertexHandle(int(v)),
                            {a.vertex_normals[3 * v], a.vertex_normals[3 * v + 1], a.vertex_normals[3 * v + 2]});
    if (!a.vertex_colors.empty()) {
        mesh.request_vertex_colors();
        for (size_t v = 0; v < nv; ++v)
            mesh.set_color(OpenMesh::VertexHandle(int(v)), {a.vertex_colors[4 * v], a.vertex_colors[4 * v + 1],
                                                            a.vertex_colors[4 * v + 2], a.vertex_colors[4 * v + 3]});
    }
    if (!a.vertex_texcoords.empty()) {
        mesh.request_vertex_texcoords2D();
        for (size_t v = 0; v < nv; ++v)
            mesh.set_texcoord2D(OpenMesh::VertexHandle(int(v)), {a.vertex_texcoords[2 * v], a.vertex_texcoords[2 * v + 1]});
    }
    const bool face_colors = !a.face_colors.empty();
    if (face_colors) mesh.request_face_colors();

    std::vector<uint32_t> corners;
    std::vector<OpenMesh::VertexHandle> handles;
    auto add = [&](size_t f, const std::vector<OpenMesh::VertexHandle>& hs) {
        auto fh = mesh.add_face(hs);
        if (!fh.is_valid()) {
            // Non-manifold edge or vertex: give this face its own copies of
            // the vertices, remembering where they came from.
            std::vector<OpenMesh::VertexHandle> copies;
            for (auto vh : hs) {
                auto c = mesh.add_vertex(mesh.point(vh));
                mesh.property(obj.vertex_source_index(), c) = mesh.property(obj.vertex_source_index(), vh);
                if (mesh.has_vertex_colors()) mesh.set_color(c, mesh.color(vh));
                if (!a.vertex_normals.empty()) mesh.set_normal(c, mesh.normal(vh));
                if (mesh.has_vertex_texcoords2D()) mesh.set_texcoord2D(c, mesh.texcoord2D(vh));
                copies.push_back(c);
            }
            if (report) report->duplicated_vertices += copies.size();
            fh = mesh.add_face(copies);
        }
        if (fh.is_valid() && face_colors)
            mesh.set_color(fh, {a.face_colors[4 * f], a.face_colors[4 * f + 1], a.face_colors[4 * f + 2], a.face_colors[4 * f + 3]});
    };
    for (size_t f = 0; f < a.n_faces(); ++f) {
        clean_face(&a.face_indices[a.face_offsets[f]], a.face_offsets[f + 1] - a.face_offsets[f], corners);
        if (corners.size() < 3 || has_repeats(corners)) {
            if (report) ++report->skipped_faces;
            continue;
        }
        if (triangulate && corners.size() > 3) {
            for (size_t k = 1; k + 1 < corners.size(); ++k)
                add(f, {OpenMesh::VertexHandle(int(corners[0])), OpenMesh::VertexHandle(int(corners[k])),
                        OpenMesh::VertexHandle(int(corners[k + 1]))});
            continue;
        }
        handles.clear();
        for (uint32_t c : corners) handles.push_back(OpenMesh::VertexHandle(int(c)));
        add(f, handles);
    }
    omerr().enable();
    mesh.update_face_normals();
    if (a.vertex_normals.empty()) mesh.update_vertex_normals();
}

template <class Obj>
MeshArrays arrays_of(const Obj& obj, bool source_indices) {
    const auto& mesh = obj.mesh();
    MeshArrays a;
    a.points.resize(3 * mesh.n_vertices());
    std::copy_n(mesh.points()[0].data(), a.points.size(), a.points.begin());
    a.vertex_normals.resize(3 * mesh.n_vertices());
    std::copy_n(mesh.vertex_normals()[0].data(), a.vertex_normals.size(), a.vertex_normals.begin());
    if (mesh.has_vertex_colors()) {
        a.vertex_colors.resize(4 * mesh.n_vertices());
        std::copy_n(mesh.vertex_colors()[0].data(), a.vertex_colors.size(), a.vertex_colors.begin());
    }
    if (mesh.has_face_colors()) {
        a.face_colors.resize(4 * mesh.n_faces());
        for (auto fh : mesh.faces()) std::copy_n(mesh.color(fh).data(), 4, &a.face_colors[4 * size_t(fh.idx())]);
    }
    a.face_offsets.reserve(mesh.n_faces() + 1);
    a.face_offsets.push_back(0);
    for (auto fh : mesh.faces()) {
        for (auto vh : mesh.fv_range(fh)) {
            int src = mesh.property(obj.vertex_source_index(), vh);
            a.face_indices.push_back(source_indices && src >= 0 ? uint32_t(src) : uint32_t(vh.idx()));
        }
        a.face_offsets.push_back(uint32_t(a.face_indices.size()));
    }
    if (mesh.n_faces() == 0) a.face_offsets.clear();
    return a;
}

}  // namespace

std::unique_ptr<TriangleMeshObject> build_triangle_mesh(const MeshArrays& a, BuildReport* report) {
    auto obj = std::make_unique<TriangleMeshObject>();
    fill(*obj, a, true, report);
    return obj;
}

std::unique_ptr<PolyMeshObject> build_poly_mesh(const MeshArrays& a, BuildReport* report) {
    auto obj = std::make_unique<PolyMeshObject>();
    fill(*obj, a, false, report);
    return obj;
}

std::unique_ptr<DataObject> build_mesh(const MeshArrays& a, bool force_triangles, BuildReport* report) {
    if (force_triangles || a.all_triangles()) return build_triangle_mesh(a, report);
    return build_poly_mesh(a, report);
}

MeshArrays to_arrays(const TriangleMeshObject& m) { return arrays_of(m, false); }
MeshArrays to_arrays(const PolyMeshObject& m) { return arrays_of(m, false); }
MeshArrays to_source_arrays(const TriangleMeshObject& m) { return arrays_of(m, true); }
MeshArrays to_source_arrays(const PolyMeshObject& m) { return arrays_of(m, true); }

}  // namespace of
