#include "openflipper/plugins/holefiller/hole_triangulation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace of::holes {

using V3 = OpenMesh::Vec3d;

std::vector<HH> loop_of(const TriMesh& mesh, HH h) {
    std::vector<HH> loop;
    HH start = h;
    do {
        loop.push_back(h);
        h = mesh.next_halfedge_handle(h);
    } while (h != start && loop.size() <= mesh.n_halfedges());
    return loop;
}

std::vector<std::vector<HH>> boundary_loops(const TriMesh& mesh) {
    std::vector<uint8_t> seen(mesh.n_halfedges(), 0);
    std::vector<std::vector<HH>> loops;
    for (auto h : mesh.halfedges()) {
        if (!mesh.is_boundary(h) || seen[size_t(h.idx())]) continue;
        loops.push_back(loop_of(mesh, h));
        for (HH x : loops.back()) seen[size_t(x.idx())] = 1;
    }
    return loops;
}

namespace {

// Lexicographic weight: the largest dihedral angle first, then the area.
struct Weight {
    double angle = std::numeric_limits<double>::infinity(), area = std::numeric_limits<double>::infinity();
    bool operator<(const Weight& o) const { return angle < o.angle || (angle == o.angle && area < o.area); }
    bool finite() const { return std::isfinite(angle); }
};

V3 unit_normal(const V3& a, const V3& b, const V3& c) {
    V3 n = OpenMesh::cross(b - a, c - a);
    double l = n.norm();
    return l > 0 ? n / l : n;
}

double angle_between(const V3& n1, const V3& n2) {
    return std::atan2(OpenMesh::cross(n1, n2).norm(), OpenMesh::dot(n1, n2));
}

std::vector<std::array<VH, 3>> fan(TriMesh& mesh, const std::vector<VH>& v) {
    std::set<int> distinct;
    for (VH x : v) distinct.insert(x.idx());
    if (distinct.size() != v.size()) return {};  // a repeated vertex would make a fan edge non-manifold
    V3 c(0, 0, 0);
    for (VH x : v) c += mesh.point(x);
    VH center = mesh.add_vertex(c / double(v.size()));
    std::vector<std::array<VH, 3>> tris;
    for (size_t i = 0; i < v.size(); ++i) tris.push_back({v[i], v[(i + 1) % v.size()], center});
    return tris;
}

}  // namespace

std::vector<std::array<VH, 3>> triangulate(TriMesh& mesh, const std::vector<HH>& loop, size_t max_dp) {
    const size_t n = loop.size();
    std::vector<VH> v(n);
    std::vector<V3> p(n);
    for (size_t i = 0; i < n; ++i) v[i] = mesh.from_vertex_handle(loop[i]), p[i] = mesh.point(v[i]);
    if (n < 3) return {};
    if (n == 3) return {{v[0], v[1], v[2]}};
    if (n > max_dp) return fan(mesh, v);

    // Normal of the mesh face beside boundary edge (i, i+1) (none: zero).
    std::vector<V3> outside(n, V3(0, 0, 0));
    for (size_t i = 0; i < n; ++i) {
        auto f = mesh.face_handle(mesh.opposite_halfedge_handle(loop[i]));
        if (f.is_valid()) {
            auto h = mesh.halfedge_handle(f);
            V3 a = mesh.point(mesh.from_vertex_handle(h)), b = mesh.point(mesh.to_vertex_handle(h)),
               c = mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(h)));
            outside[i] = unit_normal(a, b, c);
        }
    }
    // An edge (i, k) that is not on the loop may not exist in the mesh already.
    auto edge_free = [&](size_t i, size_t k) {
        if (k == i + 1 || (i == 0 && k == n - 1)) return true;
        return v[i] != v[k] && !mesh.find_halfedge(v[i], v[k]).is_valid();
    };
    std::vector<Weight> W(n * n);
    std::vector<int> apex(n * n, -1);
    auto at = [n](size_t i, size_t k) { return i * n + k; };
    for (size_t i = 0; i + 1 < n; ++i) W[at(i, i + 1)] = {0, 0};
    // The normal of the triangle chosen for (i, k), or the mesh's beside a loop edge.
    auto side_normal = [&](size_t i, size_t k) {
        if (k == i + 1) return outside[i];
        size_t m = size_t(apex[at(i, k)]);
        return unit_normal(p[i], p[m], p[k]);
    };
    for (size_t len = 2; len < n; ++len) {
        for (size_t i = 0; i + len < n; ++i) {
            const size_t k = i + len;
            if (!edge_free(i, k)) continue;
            Weight best;
            int best_m = -1;
            for (size_t m = i + 1; m < k; ++m) {
                const Weight &a = W[at(i, m)], &b = W[at(m, k)];
                if (!a.finite() || !b.finite() || v[m] == v[i] || v[m] == v[k]) continue;
                V3 nt = unit_normal(p[i], p[m], p[k]);
                double ang = std::max({a.angle, b.angle, angle_between(nt, side_normal(i, m)), angle_between(nt, side_normal(m, k))});
                if (k == n - 1 && i == 0) ang = std::max(ang, angle_between(nt, outside[n - 1]));  // the closing edge
                Weight w{ang, a.area + b.area + 0.5 * OpenMesh::cross(p[m] - p[i], p[k] - p[i]).norm()};
                if (w < best) best = w, best_m = int(m);
            }
            W[at(i, k)] = best, apex[at(i, k)] = best_m;
        }
    }
    if (apex[at(0, n - 1)] < 0) return fan(mesh, v);
    std::vector<std::array<VH, 3>> tris;
    std::vector<std::pair<size_t, size_t>> todo{{0, n - 1}};
    while (!todo.empty()) {
        auto [i, k] = todo.back();
        todo.pop_back();
        if (k < i + 2) continue;
        size_t m = size_t(apex[at(i, k)]);
        tris.push_back({v[i], v[m], v[k]});
        todo.push_back({i, m}), todo.push_back({m, k});
    }
    return tris;
}

}  // namespace of::holes
