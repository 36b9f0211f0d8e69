#include "openflipper/plugins/subdivider/region_subdivision.h"

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "openflipper/core/errors.h"

namespace of::subdivision {

namespace {

using VH = TriMesh::VertexHandle;
using FH = TriMesh::FaceHandle;
using EH = TriMesh::EdgeHandle;
using Point = TriMesh::Point;

bool in_region(const TriMesh& m, OpenMesh::FPropHandleT<uint8_t> in, FH f) { return f.is_valid() && m.property(in, f); }

// An edge to split: every face beside it lies in the region.
bool splits(const TriMesh& m, OpenMesh::FPropHandleT<uint8_t> in, EH e) {
    const FH f0 = m.face_handle(m.halfedge_handle(e, 0)), f1 = m.face_handle(m.halfedge_handle(e, 1));
    return (f0.is_valid() || f1.is_valid()) && (!f0.is_valid() || in_region(m, in, f0)) && (!f1.is_valid() || in_region(m, in, f1));
}

Point edge_point(const TriMesh& m, EH e, RegionScheme scheme) {
    const auto h0 = m.halfedge_handle(e, 0), h1 = m.halfedge_handle(e, 1);
    const Point a = m.point(m.to_vertex_handle(h0)), b = m.point(m.to_vertex_handle(h1));
    if (scheme == RegionScheme::Midpoint || m.is_boundary(e)) return 0.5 * (a + b);
    const Point c = m.point(m.to_vertex_handle(m.next_halfedge_handle(h0)));
    const Point d = m.point(m.to_vertex_handle(m.next_halfedge_handle(h1)));
    return 0.375 * (a + b) + 0.125 * (c + d);
}

// Loop's vertex rule (OpenMesh LoopT's weights) for an inner vertex.
Point vertex_point(const TriMesh& m, VH v) {
    Point sum(0, 0, 0);
    int n = 0;
    for (auto w : m.vv_range(v)) sum += m.point(w), ++n;
    const double t = 0.375 + 0.25 * std::cos(2 * std::numbers::pi / n);
    const double beta = (0.625 - t * t) / n;
    return (1 - n * beta) * m.point(v) + beta * sum;
}

// The triangles of face (a, b, c) split by the new vertices on its edges:
// mid[k] on the edge from corner k to corner k+1, or invalid.
void split_face(const std::array<VH, 3>& v, const std::array<VH, 3>& mid, std::vector<std::array<VH, 3>>& out) {
    int k = 0;
    for (const VH& x : mid) k += x.is_valid();
    if (k == 3) {
        out.push_back({v[0], mid[0], mid[2]});
        out.push_back({v[1], mid[1], mid[0]});
        out.push_back({v[2], mid[2], mid[1]});
        out.push_back({mid[0], mid[1], mid[2]});
        return;
    }
    for (int s = 0; s < 3; ++s) {
        const int s1 = (s + 1) % 3, s2 = (s + 2) % 3;
        if (k == 1 && mid[s].is_valid()) {  // corners s, s+1 split at mid[s]
            out.push_back({v[s], mid[s], v[s2]});
            out.push_back({mid[s], v[s1], v[s2]});
            return;
        }
        if (k == 2 && !mid[s].is_valid()) {  // edges s+1 and s+2 split
            out.push_back({v[s1], mid[s1], v[s]});
            out.push_back({mid[s1], v[s2], mid[s2]});
            out.push_back({mid[s1], mid[s2], v[s]});
            return;
        }
    }
    out.push_back(v);
}

}  // namespace

void subdivide_region(TriMesh& mesh, OpenMesh::FPropHandleT<uint8_t> in, RegionScheme scheme, bool update_points) {
    // Where the old inner vertices go, before any of them moves.
    std::vector<std::pair<VH, Point>> moved;
    if (scheme == RegionScheme::Loop && update_points)
        for (auto v : mesh.vertices()) {
            if (mesh.is_boundary(v) || mesh.is_isolated(v)) continue;
            bool inner = true;
            for (auto f : mesh.vf_range(v)) inner = inner && in_region(mesh, in, f);
            if (inner) moved.emplace_back(v, vertex_point(mesh, v));
        }
    // The new vertices, one per split edge.
    std::vector<VH> edge_vertex(mesh.n_edges());
    for (auto e : mesh.edges()) {
        if (!splits(mesh, in, e)) continue;
        const VH a = mesh.to_vertex_handle(mesh.halfedge_handle(e, 0)), b = mesh.to_vertex_handle(mesh.halfedge_handle(e, 1));
        const VH x = mesh.add_vertex(edge_point(mesh, e, scheme));
        const Point p = mesh.point(x);
        mesh.copy_all_properties(a, x, true);  // the object's "v:" properties (selection...) count as built in
        mesh.set_point(x, p);
        if (mesh.has_vertex_colors()) mesh.set_color(x, 0.5f * (mesh.color(a) + mesh.color(b)));
        if (mesh.has_vertex_texcoords2D()) mesh.set_texcoord2D(x, 0.5f * (mesh.texcoord2D(a) + mesh.texcoord2D(b)));
        edge_vertex[size_t(e.idx())] = x;
    }
    // Each region face's triangles, then the faces replaced by them.
    std::vector<std::pair<FH, std::vector<std::array<VH, 3>>>> pieces;
    for (auto f : mesh.faces()) {
        if (!in_region(mesh, in, f)) continue;
        std::array<VH, 3> v, mid;
        int k = 0;
        for (auto h : mesh.fh_range(f)) {
            v[size_t(k)] = mesh.from_vertex_handle(h);
            mid[size_t(k)] = edge_vertex[size_t(mesh.edge_handle(h).idx())];
            ++k;
        }
        std::vector<std::array<VH, 3>> tris;
        split_face(v, mid, tris);
        pieces.emplace_back(f, std::move(tris));
    }
    for (auto& [f, _] : pieces) mesh.delete_face(f, false);
    for (auto& [f, tris] : pieces)
        for (auto& t : tris) {
            const FH g = mesh.add_face(t[0], t[1], t[2]);
            if (!g.is_valid()) throw InvalidInput("the mesh is not manifold around the selected region: cannot subdivide it");
            mesh.copy_all_properties(f, g, true);  // as split_copy does: the object's "f:" properties too
            mesh.status(g).set_deleted(false);     // (f's status came along)
        }
    for (auto& [v, p] : moved) mesh.set_point(v, p);
}

}  // namespace of::subdivision
