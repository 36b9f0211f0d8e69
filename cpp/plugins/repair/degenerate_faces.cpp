#include "openflipper/plugins/repair/degenerate_faces.h"

#include <algorithm>
#include <limits>

namespace of::repair {

namespace {

using HH = TriMesh::HalfedgeHandle;

struct Shape {
    HH shortest, longest;
    double min_len = 0, height = 0;
};

Shape shape(const TriMesh& m, TriMesh::FaceHandle f) {
    Shape s;
    double max_len = -1;
    s.min_len = std::numeric_limits<double>::infinity();
    for (auto h : m.fh_range(f)) {
        double l = m.calc_edge_length(h);
        if (l < s.min_len) s.min_len = l, s.shortest = h;
        if (l > max_len) max_len = l, s.longest = h;
    }
    auto h = m.halfedge_handle(f);
    auto p0 = m.point(m.from_vertex_handle(h)), p1 = m.point(m.to_vertex_handle(h)),
         p2 = m.point(m.to_vertex_handle(m.next_halfedge_handle(h)));
    double area2 = OpenMesh::cross(p1 - p0, p2 - p0).norm();
    s.height = max_len > 0 ? area2 / max_len : 0;
    return s;
}

bool degenerate(const Shape& s, double tol) { return s.min_len <= tol || s.height <= tol; }

// Collapses the needle edge, keeping a boundary vertex where there is one.
bool collapse(TriMesh& m, HH h) {
    HH o = m.opposite_halfedge_handle(h);
    // collapse(h) removes from_vertex(h): remove the interior one.
    if (m.is_boundary(m.from_vertex_handle(h)) && !m.is_boundary(m.to_vertex_handle(h))) std::swap(h, o);
    for (HH c : {h, o})
        if (m.is_collapse_ok(c)) {
            m.collapse(c);
            return true;
        }
    return false;
}

}  // namespace

size_t count_degenerate_faces(const TriMesh& mesh, double tolerance) {
    size_t n = 0;
    for (auto f : mesh.faces()) n += degenerate(shape(mesh, f), tolerance);
    return n;
}

DegenerateResult remove_degenerate_faces(TriMesh& mesh, double tolerance) {
    DegenerateResult r;
    // A fix can make a neighbour degenerate; a few passes settle it, and a
    // last one deletes what neither a collapse nor a flip could fix.
    const int passes = 8;
    for (int pass = 0; pass <= passes; ++pass) {
        bool changed = false;
        for (auto f : mesh.faces()) {
            if (mesh.status(f).deleted()) continue;
            Shape s = shape(mesh, f);
            if (!degenerate(s, tolerance)) continue;
            if (pass == passes) {
                mesh.delete_face(f, true);
                ++r.deleted, changed = true;
                continue;
            }
            if (s.min_len <= tolerance) {
                if (collapse(mesh, s.shortest)) ++r.collapses, changed = true;
                continue;
            }
            auto e = mesh.edge_handle(s.longest);
            if (!mesh.is_boundary(e) && mesh.is_flip_ok(e)) {
                mesh.flip(e);
                ++r.flips, changed = true;
            } else if (mesh.is_boundary(e)) {
                mesh.delete_face(f, true);  // a zero-area sliver on the border: the border just moves onto it
                ++r.deleted, changed = true;
            }
        }
        if (!changed) break;
    }
    mesh.garbage_collection();
    return r;
}

}  // namespace of::repair
