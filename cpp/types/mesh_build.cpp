#include "openflipper/types/mesh_build.h"

#include <OpenMesh/Core/System/omstream.hh>

#include <algorithm>

#include "openflipper/core/errors.h"

namespace of {

namespace {

// Faces after cleaning: consecutive repeats removed, degenerate faces
// dropped, polygons fan-triangulated when asked. source[f] is the input face.
struct CleanFaces {
    std::vector<uint32_t> offsets{0};
    std::vector<uint32_t> corners;
    std::vector<uint32_t> source;
    size_t size() const { return offsets.size() - 1; }
};

bool has_repeats(std::vector<uint32_t> v) {
    std::sort(v.begin(), v.end());
    return std::adjacent_find(v.begin(), v.end()) != v.end();
}

CleanFaces clean_faces(const MeshArrays& a, bool triangulate, BuildReport* report) {
    CleanFaces c;
    c.offsets.reserve(a.n_faces() + 1);
    c.corners.reserve(a.face_indices.size());
    c.source.reserve(a.n_faces());
    std::vector<uint32_t> poly;
    auto push = [&](const uint32_t* idx, size_t n, size_t f) {
        c.corners.insert(c.corners.end(), idx, idx + n);
        c.offsets.push_back(uint32_t(c.corners.size()));
        c.source.push_back(uint32_t(f));
    };
    for (size_t f = 0; f < a.n_faces(); ++f) {
        const uint32_t* idx = &a.face_indices[a.face_offsets[f]];
        const size_t n = a.face_offsets[f + 1] - a.face_offsets[f];
        if (n == 3 && idx[0] != idx[1] && idx[1] != idx[2] && idx[0] != idx[2]) {  // the common case
            push(idx, 3, f);
            continue;
        }
        poly.clear();
        for (size_t i = 0; i < n; ++i)
            if (poly.empty() || poly.back() != idx[i]) poly.push_back(idx[i]);
        while (poly.size() > 1 && poly.front() == poly.back()) poly.pop_back();
        if (poly.size() < 3 || has_repeats(poly)) {
            if (report) ++report->skipped_faces;
            continue;
        }
        if (triangulate && poly.size() > 3) {
            for (size_t k = 1; k + 1 < poly.size(); ++k) {
                const uint32_t tri[3] = {poly[0], poly[k], poly[k + 1]};
                push(tri, 3, f);
            }
            continue;
        }
        push(poly.data(), poly.size(), f);
    }
    return c;
}

// Halfedge connectivity computed in plain arrays, with OpenMesh's numbering
// (edge e has halfedges 2e and 2e+1, edges in the order add_face would
// create them). Fails, leaving the mesh untouched, on anything add_face
// would reject or patch: edges with more than two faces, inconsistently
// oriented neighbours, vertices whose faces form more than one fan.
struct Connectivity {
    std::vector<int> to, next, face;  // per halfedge
    std::vector<int> vertex_out;      // per vertex (boundary halfedge first), -1 if isolated
    std::vector<int> face_he;         // per face

    bool build(const CleanFaces& c, size_t nv) {
        const size_t nh = c.corners.size(), nf = c.size();
        // Corner k is the halfedge corners[k] -> corners[succ(k)] of its face.
        std::vector<uint32_t> succ(nh), face_of(nh);
        for (size_t f = 0; f < nf; ++f)
            for (uint32_t k = c.offsets[f]; k < c.offsets[f + 1]; ++k) {
                succ[k] = k + 1 < c.offsets[f + 1] ? k + 1 : c.offsets[f];
                face_of[k] = uint32_t(f);
            }
        // Outgoing corner halfedges per vertex (counting sort).
        std::vector<uint32_t> out_start(nv + 1, 0), out(nh);
        for (uint32_t v : c.corners) ++out_start[v + 1];
        for (size_t v = 0; v < nv; ++v) out_start[v + 1] += out_start[v];
        {
            std::vector<uint32_t> fillpos(out_start.begin(), out_start.end() - 1);
            for (uint32_t k = 0; k < nh; ++k) out[fillpos[c.corners[k]]++] = k;
        }
        // Opposite corner of each corner halfedge, or none (boundary). A
        // second u->v halfedge shows up as a partner conflict here or as a
        // second boundary halfedge at v below.
        constexpr uint32_t kNone = UINT32_MAX;
        std::vector<uint32_t> partner(nh, kNone);
        for (uint32_t k = 0; k < nh; ++k) {
            if (partner[k] != kNone) continue;  // found from its partner
            const uint32_t u = c.corners[k], v = c.corners[succ[k]];
            for (uint32_t i = out_start[v]; i < out_start[v + 1]; ++i) {
                const uint32_t p = out[i];
                if (c.corners[succ[p]] != u) continue;
                if (partner[k] != kNone || partner[p] != kNone) return false;  // more than two faces at the edge
                partner[k] = p;
                partner[p] = k;
            }
        }
        // Edges in creation order; corner k becomes halfedge he[k].
        std::vector<int> he(nh);
        size_t ne = 0;
        for (uint32_t k = 0; k < nh; ++k) he[k] = (partner[k] != kNone && partner[k] < k) ? he[partner[k]] ^ 1 : int(2 * ne++);
        to.assign(2 * ne, -1);
        next.assign(2 * ne, -1);
        face.assign(2 * ne, -1);
        for (uint32_t k = 0; k < nh; ++k) {
            to[size_t(he[k])] = int(c.corners[succ[k]]);
            next[size_t(he[k])] = he[succ[k]];
            face[size_t(he[k])] = int(face_of[k]);
        }
        // Boundary halfedges: a vertex may start at most one (else it joins several fans).
        std::vector<int> boundary_out(nv, -1);
        for (uint32_t k = 0; k < nh; ++k) {
            if (partner[k] != kNone) continue;
            const size_t b = size_t(he[k] ^ 1);
            to[b] = int(c.corners[k]);
            int& slot = boundary_out[c.corners[succ[k]]];
            if (slot >= 0) return false;
            slot = int(b);
        }
        for (size_t h = 0; h < 2 * ne; ++h)
            if (face[h] < 0) {
                next[h] = boundary_out[size_t(to[h])];
                if (next[h] < 0) return false;
            }
        vertex_out.assign(nv, -1);
        for (size_t v = 0; v < nv; ++v) {
            const uint32_t deg = out_start[v + 1] - out_start[v];
            if (deg == 0) continue;
            const int start = boundary_out[v] >= 0 ? boundary_out[v] : he[out[out_start[v]]];
            vertex_out[v] = start;
            // One fan: rotating around v visits every outgoing halfedge.
            const uint32_t expected = deg + (boundary_out[v] >= 0 ? 1 : 0);
            uint32_t seen = 0;
            int h = start;
            do {
                ++seen;
                h = next[size_t(h ^ 1)];
            } while (h != start && seen <= expected);
            if (seen != expected) return false;
        }
        face_he.resize(nf);
        for (size_t f = 0; f < nf; ++f) face_he[f] = he[c.offsets[f + 1] - 1];  // as add_face: fv starts at corner 0
        return true;
    }
};

template <class Obj>
void copy_vertex_attributes(Obj& obj, const MeshArrays& a) {
    auto& mesh = obj.mesh();
    const size_t nv = a.n_vertices();
    for (size_t v = 0; v < nv; ++v) {
        const OpenMesh::VertexHandle vh{int(v)};
        mesh.set_point(vh, typename Obj::Mesh::Point(a.points[3 * v], a.points[3 * v + 1], a.points[3 * v + 2]));
        mesh.property(obj.vertex_source_index(), vh) = 0;  // an original vertex
    }
    if (!a.vertex_normals.empty())
        for (size_t v = 0; v < nv; ++v)
            mesh.set_normal(OpenMesh::VertexHandle(int(v)), {a.vertex_normals[3 * v], a.vertex_normals[3 * v + 1], a.vertex_normals[3 * v + 2]});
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
}

// Manifold input: connectivity written straight into OpenMesh's arrays.
template <class Obj>
void build_direct(Obj& obj, const MeshArrays& a, const CleanFaces& c, const Connectivity& k) {
    auto& mesh = obj.mesh();
    mesh.resize(a.n_vertices(), k.to.size() / 2, c.size());
    copy_vertex_attributes(obj, a);
    for (size_t h = 0; h < k.to.size(); ++h) {
        const OpenMesh::HalfedgeHandle hh{int(h)};
        mesh.set_vertex_handle(hh, OpenMesh::VertexHandle(k.to[h]));
        mesh.set_face_handle(hh, OpenMesh::FaceHandle(k.face[h]));
        mesh.set_next_halfedge_handle(hh, OpenMesh::HalfedgeHandle(k.next[h]));
    }
    for (size_t v = 0; v < k.vertex_out.size(); ++v)
        mesh.set_halfedge_handle(OpenMesh::VertexHandle(int(v)), OpenMesh::HalfedgeHandle(k.vertex_out[v]));
    for (size_t f = 0; f < c.size(); ++f) mesh.set_halfedge_handle(OpenMesh::FaceHandle(int(f)), OpenMesh::HalfedgeHandle(k.face_he[f]));
    if (!a.face_colors.empty()) {
        mesh.request_face_colors();
        for (size_t f = 0; f < c.size(); ++f) {
            const float* col = &a.face_colors[4 * size_t(c.source[f])];
            mesh.set_color(OpenMesh::FaceHandle(int(f)), {col[0], col[1], col[2], col[3]});
        }
    }
}

// Any input: face by face through add_face; a face add_face rejects
// (non-manifold edge or vertex) gets its own copies of its vertices,
// remembering where they came from.
template <class Obj>
void build_incremental(Obj& obj, const MeshArrays& a, const CleanFaces& c, BuildReport* report) {
    auto& mesh = obj.mesh();
    mesh.reserve(a.n_vertices(), c.corners.size(), c.size());
    mesh.resize(a.n_vertices(), 0, 0);
    copy_vertex_attributes(obj, a);
    const bool face_colors = !a.face_colors.empty();
    if (face_colors) mesh.request_face_colors();
    const bool normals = !a.vertex_normals.empty();
    omerr().disable();  // failed add_face is handled below, not printed
    std::vector<OpenMesh::VertexHandle> hs;
    for (size_t f = 0; f < c.size(); ++f) {
        hs.clear();
        for (uint32_t i = c.offsets[f]; i < c.offsets[f + 1]; ++i) hs.push_back(OpenMesh::VertexHandle(int(c.corners[i])));
        auto fh = mesh.add_face(hs);
        if (!fh.is_valid()) {
            std::vector<OpenMesh::VertexHandle> copies;
            for (auto vh : hs) {
                auto cv = mesh.add_vertex(mesh.point(vh));
                mesh.property(obj.vertex_source_index(), cv) = vh.idx() + 1;  // a copy of vh
                if (mesh.has_vertex_colors()) mesh.set_color(cv, mesh.color(vh));
                if (normals) mesh.set_normal(cv, mesh.normal(vh));
                if (mesh.has_vertex_texcoords2D()) mesh.set_texcoord2D(cv, mesh.texcoord2D(vh));
                copies.push_back(cv);
            }
            if (report) report->duplicated_vertices += copies.size();
            fh = mesh.add_face(copies);
        }
        if (fh.is_valid() && face_colors) {
            const float* col = &a.face_colors[4 * size_t(c.source[f])];
            mesh.set_color(fh, {col[0], col[1], col[2], col[3]});
        }
    }
    omerr().enable();
}

// Vertex normals as OpenMesh's update_vertex_normals computes them (the
// normalised sum of the adjacent face normals), accumulated over the faces.
template <class Mesh>
void update_vertex_normals_from_faces(Mesh& mesh, const CleanFaces& c) {
    std::vector<OpenMesh::Vec3d> sum(mesh.n_vertices(), OpenMesh::Vec3d(0, 0, 0));
    for (size_t f = 0; f < c.size(); ++f) {
        const auto n = mesh.normal(OpenMesh::FaceHandle(int(f)));
        for (uint32_t i = c.offsets[f]; i < c.offsets[f + 1]; ++i) sum[c.corners[i]] += n;
    }
    for (size_t v = 0; v < sum.size(); ++v) {
        const double l = sum[v].norm();
        mesh.set_normal(OpenMesh::VertexHandle(int(v)), l != 0.0 ? sum[v] / l : sum[v]);
    }
}

template <class Obj>
void fill(Obj& obj, const MeshArrays& a, bool triangulate, BuildReport* report) {
    const size_t nv = a.n_vertices();
    for (uint32_t i : a.face_indices)
        if (i >= nv)
            throw InvalidInput("face index " + std::to_string(i) + " out of range (the mesh has " + std::to_string(nv) + " vertices)");
    const CleanFaces c = clean_faces(a, triangulate, report);
    Connectivity k;
    const bool direct = k.build(c, nv);
    if (direct)
        build_direct(obj, a, c, k);
    else
        build_incremental(obj, a, c, report);
    auto& mesh = obj.mesh();
    mesh.update_face_normals();
    if (!a.vertex_normals.empty()) return;
    if (direct)
        update_vertex_normals_from_faces(mesh, c);
    else
        mesh.update_vertex_normals();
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
    a.face_indices.reserve(mesh.n_halfedges() / 2 + mesh.n_faces());
    a.face_offsets.push_back(0);
    // Source mode: a split copy maps back to its original; the copies are
    // then unreferenced and dropped (readers append them after the originals).
    const int nv = int(mesh.n_vertices());
    auto source_of = [&](OpenMesh::VertexHandle vh) {
        int src = mesh.property(obj.vertex_source_index(), vh) - 1;
        return source_indices && src >= 0 && src < nv ? src : vh.idx();
    };
    int kept = nv;
    if (source_indices)
        while (kept > 0 && source_of(OpenMesh::VertexHandle(kept - 1)) != kept - 1) --kept;
    for (auto fh : mesh.faces()) {
        for (auto vh : mesh.fv_range(fh)) a.face_indices.push_back(uint32_t(source_of(vh)));
        a.face_offsets.push_back(uint32_t(a.face_indices.size()));
    }
    if (mesh.n_faces() == 0) a.face_offsets.clear();
    if (kept < nv) a.points.resize(3 * size_t(kept));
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
