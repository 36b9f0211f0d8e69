#include "openflipper/types/mesh_build.h"

#include <OpenMesh/Core/System/omstream.hh>

#include <algorithm>

#include "openflipper/core/errors.h"

namespace of {

namespace {

// Faces after cleaning: consecutive repeats removed, degenerate faces
// dropped, polygons fan-triangulated when asked. A view on the input
// arrays when nothing needed cleaning (the common case), else owned copies.
// source(f) is the input face of face f.
struct CleanFaces {
    const uint32_t* offsets = nullptr;
    const uint32_t* corners = nullptr;
    size_t n = 0;
    bool triangles = true;  // every face has 3 corners
    std::vector<uint32_t> own_offsets{0}, own_corners, own_source;

    size_t size() const { return n; }
    size_t n_corners() const { return offsets[n]; }
    uint32_t source(size_t f) const { return own_source.empty() ? uint32_t(f) : own_source[f]; }
};

bool has_repeats(std::vector<uint32_t> v) {
    std::sort(v.begin(), v.end());
    return std::adjacent_find(v.begin(), v.end()) != v.end();
}

bool clean_triangles(const MeshArrays& a) {
    if (a.face_indices.size() != 3 * a.n_faces()) return false;
    for (size_t f = 0; f < a.n_faces(); ++f) {
        const uint32_t* t = &a.face_indices[3 * f];
        if (a.face_offsets[f] != 3 * f || t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return false;
    }
    return true;
}

void clean_faces(const MeshArrays& a, bool triangulate, BuildReport* report, CleanFaces& c) {
    if (a.n_faces() > 0 && clean_triangles(a)) {
        c.offsets = a.face_offsets.data();
        c.corners = a.face_indices.data();
        c.n = a.n_faces();
        return;
    }
    c.own_offsets.reserve(a.n_faces() + 1);
    c.own_corners.reserve(a.face_indices.size());
    c.own_source.reserve(a.n_faces());
    std::vector<uint32_t> poly;
    auto push = [&](const uint32_t* idx, size_t n, size_t f) {
        c.own_corners.insert(c.own_corners.end(), idx, idx + n);
        c.own_offsets.push_back(uint32_t(c.own_corners.size()));
        c.own_source.push_back(uint32_t(f));
        c.triangles &= n == 3;
    };
    for (size_t f = 0; f < a.n_faces(); ++f) {
        const uint32_t* idx = &a.face_indices[a.face_offsets[f]];
        const size_t n = a.face_offsets[f + 1] - a.face_offsets[f];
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
    c.offsets = c.own_offsets.data();
    c.corners = c.own_corners.data();
    c.n = c.own_offsets.size() - 1;
}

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

template <class Obj>
void copy_face_colors(Obj& obj, const MeshArrays& a, const CleanFaces& c, size_t f, OpenMesh::FaceHandle fh) {
    const float* col = &a.face_colors[4 * size_t(c.source(f))];
    obj.mesh().set_color(fh, {col[0], col[1], col[2], col[3]});
}

enum class Built { Ok, Split, Fallback };

// Vertices to split: corner k moves to vertex n_vertices + new_vertex[k]
// (when set), a copy of vertex_of[new_vertex[k]].
struct FanSplits {
    std::vector<uint32_t> vertex_of;
    std::vector<std::pair<uint32_t, uint32_t>> moves;  // (corner, new vertex number)
};

// The fans of vertex u (its deg outgoing corners, partner-or-none in he):
// open ones (ending at a boundary) and closed ones. OpenMesh represents
// several open fans at a vertex but not a closed fan beside another, so
// closed fans beside others get their own vertex (a copy of u). Sets
// *open_fans; false when the corners do not form fans.
template <class Succ, class Pred>
bool split_fans(uint32_t u, const uint32_t* corners, uint32_t deg, const std::vector<uint32_t>& he, Succ succ, Pred pred,
                FanSplits& splits, uint32_t* open_fans) {
    constexpr uint32_t kNone = UINT32_MAX;
    std::vector<uint32_t> fan_of(deg, kNone);
    auto slot = [&](uint32_t k) {
        for (uint32_t i = 0; i < deg; ++i)
            if (corners[i] == k) return i;
        return kNone;
    };
    uint32_t fans = 0;
    auto walk = [&](uint32_t start) {
        uint32_t k = start;
        for (uint32_t steps = 0; steps <= deg; ++steps) {
            const uint32_t i = slot(k);
            if (i == kNone || fan_of[i] != kNone) return i != kNone && k == start && steps > 0;
            fan_of[i] = fans;
            if (he[k] == kNone) return true;
            k = succ(he[k]);
        }
        return false;
    };
    for (int pass = 0; pass < 2; ++pass) {
        for (uint32_t i = 0; i < deg; ++i) {
            if (fan_of[i] != kNone || (pass == 0 && he[pred(corners[i])] != kNone)) continue;
            if (!walk(corners[i])) return false;
            ++fans;
        }
        if (pass == 0) *open_fans = fans;
    }
    // Fans 0 .. open-1 are open, the rest closed; u keeps the open ones (or the first closed one).
    const uint32_t keep = *open_fans > 0 ? *open_fans : 1;
    const uint32_t first_new = uint32_t(splits.vertex_of.size());
    for (uint32_t f = keep; f < fans; ++f) splits.vertex_of.push_back(u);
    for (uint32_t i = 0; i < deg; ++i)
        if (fan_of[i] >= keep) splits.moves.emplace_back(corners[i], first_new + fan_of[i] - keep);
    return true;
}

// a with the split vertices appended (copies of their attributes) and the
// cleaned faces re-pointed at them.
MeshArrays apply_splits(const MeshArrays& a, const CleanFaces& c, const FanSplits& s) {
    MeshArrays b;
    const size_t nv = a.n_vertices();
    auto extend = [&](const auto& src, auto& dst, size_t dim) {
        if (src.empty()) return;
        dst = src;
        for (uint32_t v : s.vertex_of) dst.insert(dst.end(), src.begin() + ptrdiff_t(dim * v), src.begin() + ptrdiff_t(dim * (v + 1)));
    };
    extend(a.points, b.points, 3);
    extend(a.vertex_normals, b.vertex_normals, 3);
    extend(a.vertex_colors, b.vertex_colors, 4);
    extend(a.vertex_texcoords, b.vertex_texcoords, 2);
    b.face_offsets.assign(c.offsets, c.offsets + c.size() + 1);
    b.face_indices.assign(c.corners, c.corners + c.n_corners());
    for (auto [k, v] : s.moves) b.face_indices[k] = uint32_t(nv + v);
    if (!a.face_colors.empty())
        for (size_t f = 0; f < c.size(); ++f)
            b.face_colors.insert(b.face_colors.end(), a.face_colors.begin() + ptrdiff_t(4 * c.source(f)),
                                 a.face_colors.begin() + ptrdiff_t(4 * c.source(f) + 4));
    return b;
}

// Manifold input: the halfedge structure written straight into OpenMesh's
// arrays, with the numbering add_face would give (edge e has halfedges 2e
// and 2e+1, edges created in face-corner order, a face's halfedge ends at
// its first corner). Returns Split, with the mesh untouched, when vertices
// whose faces form several fans must be split first, and Fallback on what
// add_face would reject: edges with more than two faces, inconsistently
// oriented neighbours.
template <class Obj>
Built build_direct(Obj& obj, const MeshArrays& a, const CleanFaces& c, FanSplits& splits) {
    using HH = OpenMesh::HalfedgeHandle;
    const size_t nv = a.n_vertices(), nh = c.n_corners(), nf = c.size();
    const uint32_t* corner = c.corners;
    // Corner k is the halfedge corner[k] -> corner[succ(k)] of face face_of(k).
    std::vector<uint32_t> succ_v, pred_v, face_v;
    if (!c.triangles) {
        succ_v.resize(nh);
        pred_v.resize(nh);
        face_v.resize(nh);
        for (size_t f = 0; f < nf; ++f)
            for (uint32_t k = c.offsets[f]; k < c.offsets[f + 1]; ++k) {
                succ_v[k] = k + 1 < c.offsets[f + 1] ? k + 1 : c.offsets[f];
                pred_v[succ_v[k]] = k;
                face_v[k] = uint32_t(f);
            }
    }
    const bool tri = c.triangles;
    auto succ = [&](uint32_t k) { return tri ? (k % 3 == 2 ? k - 2 : k + 1) : succ_v[k]; };
    auto pred = [&](uint32_t k) { return tri ? (k % 3 == 0 ? k + 2 : k - 1) : pred_v[k]; };
    auto face_of = [&](uint32_t k) { return tri ? k / 3 : face_v[k]; };

    // Outgoing corners per vertex (counting sort), then each corner's partner.
    std::vector<uint32_t> out_start(nv + 1, 0);
    for (size_t k = 0; k < nh; ++k) ++out_start[corner[k] + 1];
    for (size_t v = 0; v < nv; ++v) out_start[v + 1] += out_start[v];
    constexpr uint32_t kNone = UINT32_MAX;
    std::vector<uint32_t> he(nh, kNone);  // first the partner corner, then the halfedge index
    bool several_open = false;
    {
        // out[i]: a corner leaving u; out_to[i]: where it goes (kept beside it for the search).
        std::vector<uint32_t> out(nh), out_to(nh), fillpos(out_start.begin(), out_start.end() - 1);
        for (uint32_t k = 0; k < nh; ++k) {
            const uint32_t i = fillpos[corner[k]]++;
            out[i] = k;
            out_to[i] = corner[succ(k)];
        }
        // A second u->v corner shows up as a partner conflict here or as a
        // second boundary gap at u below.
        for (uint32_t k = 0; k < nh; ++k) {
            if (he[k] != kNone) continue;  // found from its partner
            const uint32_t u = corner[k], v = corner[succ(k)];
            for (uint32_t i = out_start[v]; i < out_start[v + 1]; ++i) {
                if (out_to[i] != u) continue;
                const uint32_t p = out[i];
                if (he[k] != kNone || he[p] != kNone) return Built::Fallback;  // more than two faces at the edge
                he[k] = p;
                he[p] = k;
            }
        }
        // One fan per vertex: rotating around u (corner k -> succ(partner(k)))
        // from its first corner visits all of u's corners; a boundary ends
        // the rotation. Vertices with several fans are split (closed fans)
        // or left to add_face (several open fans).
        for (size_t u = 0; u < nv; ++u) {
            const uint32_t b = out_start[u], deg = out_start[u + 1] - b;
            if (deg == 0) continue;
            uint32_t start = out[b], ends = 0;
            for (uint32_t i = b; i < b + deg; ++i) {
                ends += he[out[i]] == kNone;
                if (he[pred(out[i])] == kNone) start = out[i];  // its face's previous edge is on the boundary
            }
            uint32_t seen = 0;
            for (uint32_t k = start;;) {
                ++seen;
                if (he[k] == kNone) break;
                k = succ(he[k]);
                if (k == start || seen > deg) break;
            }
            if (seen == deg && ends <= 1) continue;
            uint32_t open = 0;
            if (!split_fans(uint32_t(u), &out[b], deg, he, succ, pred, splits, &open)) return Built::Fallback;
            several_open |= open > 1;
        }
    }
    if (!splits.vertex_of.empty()) return Built::Split;
    if (several_open) return Built::Fallback;  // add_face links several open fans at a vertex
    size_t ne = 0;
    std::vector<uint32_t> boundary;  // corners without a partner
    for (uint32_t k = 0; k < nh; ++k) {
        const uint32_t p = he[k];  // he[p] already holds p's halfedge when p < k
        if (p == kNone) boundary.push_back(k);
        he[k] = (p != kNone && p < k) ? he[p] ^ 1u : uint32_t(2 * ne++);
    }

    auto& mesh = obj.mesh();
    mesh.resize(nv, ne, nf);
    std::vector<int> out_he(nv, -1);  // each vertex's outgoing halfedge: a boundary one if it has one
    for (uint32_t k = 0; k < nh; ++k) {
        const HH h{int(he[k])};
        mesh.set_vertex_handle(h, OpenMesh::VertexHandle(int(corner[succ(k)])));
        mesh.set_face_handle(h, OpenMesh::FaceHandle(int(face_of(k))));
        mesh.set_next_halfedge_handle(h, HH(int(he[succ(k)])));
        out_he[corner[k]] = h.idx();
    }
    // Boundary halfedge of corner k (u -> v) runs v -> u; its next leaves u
    // along u's only boundary gap (the fan check guarantees one).
    for (uint32_t k : boundary) {
        const HH b{int(he[k] ^ 1u)};
        mesh.set_vertex_handle(b, OpenMesh::VertexHandle(int(corner[k])));
        out_he[corner[succ(k)]] = b.idx();
    }
    for (uint32_t k : boundary) {
        const HH b{int(he[k] ^ 1u)};
        mesh.set_next_halfedge_handle(b, HH(out_he[corner[k]]));
    }
    for (size_t v = 0; v < nv; ++v)
        if (out_he[v] >= 0) mesh.set_halfedge_handle(OpenMesh::VertexHandle(int(v)), HH(out_he[v]));
    for (size_t f = 0; f < nf; ++f) mesh.set_halfedge_handle(OpenMesh::FaceHandle(int(f)), HH(int(he[c.offsets[f + 1] - 1])));
    copy_vertex_attributes(obj, a);
    if (!a.face_colors.empty()) {
        mesh.request_face_colors();
        for (size_t f = 0; f < nf; ++f) copy_face_colors(obj, a, c, f, OpenMesh::FaceHandle(int(f)));
    }
    return Built::Ok;
}

// Any input: face by face through add_face; a face add_face rejects
// (non-manifold edge or vertex) gets its own copies of its vertices,
// remembering where they came from.
template <class Obj>
void build_incremental(Obj& obj, const MeshArrays& a, const CleanFaces& c, BuildReport* report) {
    auto& mesh = obj.mesh();
    mesh.reserve(a.n_vertices(), c.n_corners(), c.size());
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
                const auto p = mesh.point(vh);  // a copy: add_vertex may reallocate the points
                auto cv = mesh.add_vertex(p);
                mesh.property(obj.vertex_source_index(), cv) = vh.idx() + 1;  // a copy of vh
                if (mesh.has_vertex_colors()) mesh.set_color(cv, mesh.color(vh));
                if (normals) mesh.set_normal(cv, mesh.normal(vh));
                if (mesh.has_vertex_texcoords2D()) mesh.set_texcoord2D(cv, mesh.texcoord2D(vh));
                copies.push_back(cv);
            }
            if (report) report->duplicated_vertices += copies.size();
            fh = mesh.add_face(copies);
        }
        if (fh.is_valid() && face_colors) copy_face_colors(obj, a, c, f, fh);
    }
    omerr().enable();
}

// OpenMesh's PolyMeshT::calc_face_normal(p0, p1, p2), operation for operation.
OpenMesh::Vec3d triangle_normal(const OpenMesh::Vec3d& p0, const OpenMesh::Vec3d& p1, const OpenMesh::Vec3d& p2) {
    OpenMesh::Vec3d p1p0 = p0;
    p1p0 -= p1;
    OpenMesh::Vec3d p1p2 = p2;
    p1p2 -= p1;
    OpenMesh::Vec3d n = cross(p1p2, p1p0);
    const double length = norm(n);
    return length != 0.0 ? (n *= (1.0 / length), n) : OpenMesh::Vec3d(0, 0, 0);
}

// Face normals (as OpenMesh's calc_face_normal) and vertex normals (as its
// update_vertex_normals: the normalised sum of the adjacent face normals)
// computed over the face arrays, straight into the normal properties;
// valid when build_direct numbered the mesh.
template <class Mesh>
void update_normals_from_faces(Mesh& mesh, const CleanFaces& c, bool vertex_normals) {
    auto& fn = mesh.property(mesh.face_normals_pph()).data_vector();
    auto& vn = mesh.property(mesh.vertex_normals_pph()).data_vector();
    const auto& pts = mesh.property(mesh.points_pph()).data_vector();
    if (vertex_normals) std::fill(vn.begin(), vn.end(), OpenMesh::Vec3d(0, 0, 0));
    for (size_t f = 0; f < c.size(); ++f) {
        const uint32_t* k = c.corners + c.offsets[f];
        const auto n = Mesh::IsTriMesh  // PolyMesh uses Newell's method for triangles too
                           ? triangle_normal(pts[k[0]], pts[k[1]], pts[k[2]])
                           : mesh.calc_face_normal(OpenMesh::FaceHandle(int(f)));
        fn[f] = n;
        if (vertex_normals)
            for (uint32_t i = c.offsets[f]; i < c.offsets[f + 1]; ++i) vn[c.corners[i]] += n;
    }
    if (!vertex_normals) return;
    for (auto& n : vn) {
        const double l = n.norm();
        if (l != 0.0) n /= l;
    }
}

template <class Obj>
void fill(Obj& obj, const MeshArrays& a, bool triangulate, BuildReport* report) {
    const size_t nv = a.n_vertices();
    for (uint32_t i : a.face_indices)
        if (i >= nv)
            throw InvalidInput("face index " + std::to_string(i) + " out of range (the mesh has " + std::to_string(nv) + " vertices)");
    CleanFaces c;
    clean_faces(a, triangulate, report, c);
    auto& mesh = obj.mesh();
    FanSplits splits;
    if (build_direct(obj, a, c, splits) == Built::Ok) {
        update_normals_from_faces(mesh, c, a.vertex_normals.empty());
        return;
    }
    if (!splits.vertex_of.empty()) {
        // Closed fans beside other fans: build from arrays with those split off.
        const MeshArrays b = apply_splits(a, c, splits);
        CleanFaces cb;
        clean_faces(b, false, nullptr, cb);
        FanSplits again;
        if (build_direct(obj, b, cb, again) == Built::Ok) {
            update_normals_from_faces(mesh, cb, b.vertex_normals.empty());
        } else {
            build_incremental(obj, b, cb, report);
            mesh.update_face_normals();
            if (b.vertex_normals.empty()) mesh.update_vertex_normals();
        }
        // Split vertices (and add_face's copies of them) point at the file's vertex.
        for (size_t v = nv; v < mesh.n_vertices(); ++v) {
            int& src = mesh.property(obj.vertex_source_index(), OpenMesh::VertexHandle(int(v)));
            if (v < nv + splits.vertex_of.size()) src = int(splits.vertex_of[v - nv]) + 1;
            else if (src > int(nv)) src = int(splits.vertex_of[size_t(src - 1) - nv]) + 1;
        }
        if (report) report->duplicated_vertices += splits.vertex_of.size();
        return;
    }
    build_incremental(obj, a, c, report);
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
