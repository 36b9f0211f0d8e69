#pragma once
// The local operators of isotropic remeshing (Botsch & Kobbelt 2004, "A
// Remeshing Approach to Multiresolution Modeling"), on OpenMesh's own
// split / collapse / flip, restricted to a region of faces: the remesher
// runs them on the whole mesh or the selection, the hole filler on a new
// patch. Header-only: each plug-in is its own library.
//
// Region rules: an edge may change when every face beside it is in the
// region (a mesh-boundary edge may be split, never collapsed or flipped);
// a vertex may move or vanish when it is not on the mesh boundary, not
// locked, and all its faces are in the region. So the region's border and
// the mesh's boundary keep their vertices. Feature edges (when given) may
// be split, never collapsed or flipped, and their vertices stay.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "openflipper/core/progress.h"
#include "openflipper/types/mesh_traits.h"

namespace of::algo {

struct Region {
    TriMesh& mesh;
    OpenMesh::FPropHandleT<uint8_t> in;       // 1: the face belongs to the region (split_copy copies it to new faces)
    OpenMesh::EPropHandleT<uint8_t> feature;  // 1: a feature edge (optional; split_copy copies it too)

    bool face(TriMesh::FaceHandle f) const { return f.is_valid() && mesh.property(in, f); }
    bool is_feature(TriMesh::EdgeHandle e) const { return feature.is_valid() && mesh.property(feature, e); }
    bool edge(TriMesh::EdgeHandle e) const {
        auto f0 = mesh.face_handle(mesh.halfedge_handle(e, 0)), f1 = mesh.face_handle(mesh.halfedge_handle(e, 1));
        return (!f0.is_valid() || face(f0)) && (!f1.is_valid() || face(f1));
    }
    bool interior_edge(TriMesh::EdgeHandle e) const { return !mesh.is_boundary(e) && !is_feature(e) && edge(e); }
    bool vertex(TriMesh::VertexHandle v) const {
        if (mesh.is_boundary(v) || mesh.status(v).locked()) return false;
        for (auto h : mesh.voh_range(v))
            if (!face(mesh.face_handle(h)) || is_feature(mesh.edge_handle(h))) return false;
        return true;
    }
};

// Splits region edges longer than `high` at their midpoints, in at most 10
// passes (as PMP does): beside a long edge that may not change, a fan of
// ever new long edges could otherwise go on. Returns the number of splits.
inline size_t split_long_edges(Region& r, double high, const Progress* p = nullptr, size_t first_edge = 0) {
    TriMesh& m = r.mesh;
    size_t splits = 0;
    bool again = true;
    for (int pass = 0; pass < 10 && again; ++pass) {
        again = false;
        const size_t n = m.n_edges();
        for (size_t i = first_edge; i < n; ++i) {
            if (p && i % 4096 == 0) p->check_cancel();
            const TriMesh::EdgeHandle e{int(i)};
            if (m.status(e).deleted() || !r.edge(e) || m.calc_edge_length(e) <= high) continue;
            auto h = m.halfedge_handle(e, 0);
            m.split_copy(e, 0.5 * (m.point(m.from_vertex_handle(h)) + m.point(m.to_vertex_handle(h))));
            ++splits, again = true;
        }
    }
    return splits;
}

// Whether moving vertex v to q keeps every face around v (except those in
// `skip`) turned the same way (no fold-over) and not degenerate.
inline bool move_keeps_orientation(const TriMesh& m, TriMesh::VertexHandle v, const TriMesh::Point& q,
                                   TriMesh::VertexHandle skip = TriMesh::VertexHandle()) {
    for (auto h : m.voh_range(v)) {
        if (!m.face_handle(h).is_valid()) continue;
        auto a = m.to_vertex_handle(h), b = m.to_vertex_handle(m.next_halfedge_handle(h));
        if (a == skip || b == skip) continue;
        const auto pa = m.point(a), pb = m.point(b);
        const auto before = OpenMesh::cross(pa - m.point(v), pb - m.point(v));
        const auto after = OpenMesh::cross(pa - q, pb - q);
        if (OpenMesh::dot(before, after) <= 0.1 * before.norm() * after.norm()) return false;  // more than ~84 deg
    }
    return true;
}

// Collapses region edges shorter than `low` into one of their ends when no
// edge of the result is longer than `high` and nothing folds over.
// Garbage-collects unless told not to (handles held elsewhere stay valid,
// deleted elements stay marked). Returns the number of collapses.
inline size_t collapse_short_edges(Region& r, double low, double high, const Progress* p = nullptr,
                                   bool collect_garbage = true, size_t first_edge = 0) {
    TriMesh& m = r.mesh;
    size_t collapses = 0;
    for (bool again = true; again;) {
        again = false;
        for (size_t i = first_edge; i < m.n_edges(); ++i) {
            if (p && i % 4096 == 0) p->check_cancel();
            const TriMesh::EdgeHandle e{int(i)};
            if (m.status(e).deleted() || !r.interior_edge(e) || m.calc_edge_length(e) >= low) continue;
            for (int k = 0; k < 2; ++k) {
                auto h = m.halfedge_handle(e, k);
                auto v0 = m.from_vertex_handle(h), v1 = m.to_vertex_handle(h);  // v0 goes, v1 stays
                if (!r.vertex(v0)) continue;
                bool short_enough = true;
                for (auto w : m.vv_range(v0))
                    if ((m.point(w) - m.point(v1)).norm() > high) short_enough = false;
                if (!short_enough || !m.is_collapse_ok(h) || !move_keeps_orientation(m, v0, m.point(v1), v1)) continue;
                m.collapse(h);
                ++collapses, again = true;
                break;
            }
        }
    }
    if (collect_garbage) m.garbage_collection();
    return collapses;
}

// Whether flipping interior edge e keeps the two new triangles turned like
// the old pair and not degenerate.
inline bool flip_is_sound(const TriMesh& m, TriMesh::EdgeHandle e) {
    auto h = m.halfedge_handle(e, 0), o = m.halfedge_handle(e, 1);
    auto a = m.point(m.to_vertex_handle(h)), b = m.point(m.to_vertex_handle(o));
    auto c = m.point(m.to_vertex_handle(m.next_halfedge_handle(h))), d = m.point(m.to_vertex_handle(m.next_halfedge_handle(o)));
    // Old faces (b, a, c) and (a, b, d); new ones (c, d, a)... as OpenMesh's flip makes them: (a, c, d), (b, d, c).
    auto n_old = OpenMesh::cross(a - b, c - b) + OpenMesh::cross(b - a, d - a);
    auto n1 = OpenMesh::cross(c - a, d - a), n2 = OpenMesh::cross(d - b, c - b);
    const double l = n_old.norm();
    return OpenMesh::dot(n1, n_old) > 0.2 * n1.norm() * l && OpenMesh::dot(n2, n_old) > 0.2 * n2.norm() * l &&
           n1.norm() > 1e-12 * (c - d).sqrnorm() && n2.norm() > 1e-12 * (c - d).sqrnorm();
}

// Flips region edges where that brings the four valences closer to 6
// (4 on the boundary). Returns the number of flips.
inline size_t equalize_valences(Region& r, const Progress* p = nullptr, size_t first_edge = 0) {
    TriMesh& m = r.mesh;
    auto target = [&](TriMesh::VertexHandle v) { return m.is_boundary(v) ? 4 : 6; };
    auto dev = [&](TriMesh::VertexHandle v, int delta) {
        int d = int(m.valence(v)) + delta - target(v);
        return d * d;
    };
    size_t flips = 0;
    for (size_t i = first_edge; i < m.n_edges(); ++i) {
        if (p && i % 4096 == 0) p->check_cancel();
        const TriMesh::EdgeHandle e{int(i)};
        if (m.status(e).deleted() || !r.interior_edge(e)) continue;
        auto h = m.halfedge_handle(e, 0), o = m.halfedge_handle(e, 1);
        auto a = m.to_vertex_handle(h), b = m.to_vertex_handle(o);
        auto c = m.to_vertex_handle(m.next_halfedge_handle(h)), d = m.to_vertex_handle(m.next_halfedge_handle(o));
        int before = dev(a, 0) + dev(b, 0) + dev(c, 0) + dev(d, 0);
        int after = dev(a, -1) + dev(b, -1) + dev(c, 1) + dev(d, 1);
        if (after < before && m.is_flip_ok(e) && flip_is_sound(m, e)) m.flip(e), ++flips;
    }
    return flips;
}

// Flips region edges whose two opposite angles sum to more than pi
// (towards the intrinsic Delaunay triangulation). Returns the number of flips.
inline size_t delaunay_flips(Region& r, int max_rounds = 10, size_t first_edge = 0) {
    TriMesh& m = r.mesh;
    auto angle = [&](TriMesh::HalfedgeHandle h) {  // the angle opposite h, in h's face
        auto p0 = m.point(m.from_vertex_handle(h)), p1 = m.point(m.to_vertex_handle(h));
        auto q = m.point(m.to_vertex_handle(m.next_halfedge_handle(h)));
        auto x = p0 - q, y = p1 - q;
        return std::atan2(OpenMesh::cross(x, y).norm(), OpenMesh::dot(x, y));
    };
    size_t flips = 0;
    for (int round = 0; round < max_rounds; ++round) {
        size_t now = 0;
        for (size_t i = first_edge; i < m.n_edges(); ++i) {
            const TriMesh::EdgeHandle e{int(i)};
            if (m.status(e).deleted() || !r.interior_edge(e)) continue;
            if (angle(m.halfedge_handle(e, 0)) + angle(m.halfedge_handle(e, 1)) > std::numbers::pi + 1e-9 && m.is_flip_ok(e) &&
                flip_is_sound(m, e))
                m.flip(e), ++now;
        }
        flips += now;
        if (!now) break;
    }
    return flips;
}

// Moves every movable region vertex (from index first_vertex on) towards
// the centroid of its neighbours within its tangent plane (Jacobi style:
// all from the old positions; normals from the faces around each vertex).
inline void tangential_relaxation(Region& r, const Progress* p = nullptr, size_t first_vertex = 0) {
    TriMesh& m = r.mesh;
    std::vector<std::pair<TriMesh::VertexHandle, TriMesh::Point>> moves;
    for (size_t i = first_vertex; i < m.n_vertices(); ++i) {
        if (p && i % 4096 == 0) p->check_cancel();
        const TriMesh::VertexHandle v{int(i)};
        if (m.status(v).deleted() || !r.vertex(v)) continue;
        TriMesh::Point q(0, 0, 0), nv(0, 0, 0);
        int n = 0;
        for (auto w : m.vv_range(v)) q += m.point(w), ++n;
        for (auto h : m.voh_range(v)) {
            auto a = m.point(m.to_vertex_handle(h)), b = m.point(m.to_vertex_handle(m.next_halfedge_handle(h)));
            nv += OpenMesh::cross(a - m.point(v), b - m.point(v));  // area-weighted face normal
        }
        if (!n || nv.norm() == 0) continue;
        q /= double(n);
        nv.normalize();
        moves.push_back({v, q + nv * OpenMesh::dot(nv, m.point(v) - q)});
    }
    for (const auto& [v, q] : moves)
        if (move_keeps_orientation(m, v, q)) m.set_point(v, q);
}

}  // namespace of::algo
