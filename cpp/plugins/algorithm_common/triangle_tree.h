#pragma once
// TriangleTree: an axis-aligned bounding-box tree over triangles for exact
// closest-point queries in double precision (the remesher's projection back
// to the input, meshcompare's point-to-surface distances). Embree, behind
// cpp/selection, answers rays in float; these queries need doubles.
// Header-only: each plug-in is its own library.
#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <numeric>
#include <vector>

#include <OpenMesh/Core/Geometry/VectorT.hh>

namespace of::algo {

using Vec3 = OpenMesh::Vec3d;

// Closest point to p on segment (a, b): a + t (b - a).
inline Vec3 closest_on_segment(const Vec3& p, const Vec3& a, const Vec3& b, double& t) {
    const Vec3 ab = b - a;
    const double l2 = ab.sqrnorm();
    t = l2 > 0 ? std::clamp(OpenMesh::dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
    return a + t * ab;
}

// Closest point to p on the three edges of (a, b, c), for degenerate
// (zero-area) triangles; u, v as for closest_on_triangle.
inline Vec3 closest_on_edges(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, double& u, double& v) {
    double t0, t1, t2;
    const Vec3 q0 = closest_on_segment(p, a, b, t0), q1 = closest_on_segment(p, b, c, t1), q2 = closest_on_segment(p, a, c, t2);
    const double d0 = (q0 - p).sqrnorm(), d1 = (q1 - p).sqrnorm(), d2 = (q2 - p).sqrnorm();
    if (d0 <= d1 && d0 <= d2) return u = t0, v = 0, q0;
    if (d1 <= d2) return u = 1 - t1, v = t1, q1;
    return u = 0, v = t2, q2;
}

// Closest point to p on triangle (a, b, c) (Ericson, Real-Time Collision
// Detection 5.1.5); u, v: its barycentric weights of b and c.
inline Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, double& u, double& v) {
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = OpenMesh::dot(ab, ap), d2 = OpenMesh::dot(ac, ap);
    if (d1 <= 0 && d2 <= 0) return u = 0, v = 0, a;
    const Vec3 bp = p - b;
    const double d3 = OpenMesh::dot(ab, bp), d4 = OpenMesh::dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) return u = 1, v = 0, b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) {
        const double t = d1 / (d1 - d3);
        return u = t, v = 0, a + t * ab;
    }
    const Vec3 cp = p - c;
    const double d5 = OpenMesh::dot(ab, cp), d6 = OpenMesh::dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) return u = 0, v = 1, c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) {
        const double t = d2 / (d2 - d6);
        return u = 0, v = t, a + t * ac;
    }
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
        const double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return u = 1 - t, v = t, b + t * (c - b);
    }
    const double sum = va + vb + vc;
    if (!(sum > 0)) return closest_on_edges(p, a, b, c, u, v);  // collinear corners: no interior
    u = vb / sum, v = vc / sum;
    return a + u * ab + v * ac;
}

class TriangleTree {
public:
    struct Hit {
        double dist2 = std::numeric_limits<double>::infinity();
        int32_t triangle = -1;  // index into the triangles given to the constructor; -1: none within the bound
        Vec3 point{0, 0, 0};
        double u = 0, v = 0;    // point = (1-u-v) a + u b + v c
    };

    TriangleTree() = default;
    // points: the vertex positions; tris: 3 vertex indices per triangle (all < points.size()).
    TriangleTree(const std::vector<Vec3>& points, const std::vector<std::array<int32_t, 3>>& tris) { build(points, tris); }

    void build(const std::vector<Vec3>& points, const std::vector<std::array<int32_t, 3>>& tris) {
        const size_t n = tris.size();
        corners_.resize(n);
        for (size_t i = 0; i < n; ++i) corners_[i] = {points[size_t(tris[i][0])], points[size_t(tris[i][1])], points[size_t(tris[i][2])]};
        order_.resize(n);
        std::iota(order_.begin(), order_.end(), 0);
        centroids_.resize(n);
        for (size_t i = 0; i < n; ++i) centroids_[i] = (corners_[i][0] + corners_[i][1] + corners_[i][2]) / 3.0;
        nodes_.clear();
        nodes_.reserve(n ? 2 * (n / kLeaf + 1) : 0);
        if (n) nodes_.emplace_back(), split(0, 0, uint32_t(n));
        // Leaves read their triangles in tree order: permute once for locality.
        std::vector<std::array<Vec3, 3>> sorted(n);
        for (size_t i = 0; i < n; ++i) sorted[i] = corners_[size_t(order_[i])];
        corners_ = std::move(sorted);
        centroids_.clear();
        centroids_.shrink_to_fit();
    }

    size_t size() const { return corners_.size(); }

    // The closest point on any triangle to p, if closer than sqrt(max_dist2).
    Hit closest(const Vec3& p, double max_dist2 = std::numeric_limits<double>::infinity()) const {
        return closest_if(p, [](int32_t) { return true; }, max_dist2);
    }

    // The closest point on a triangle t with accept(t) (t: the index given
    // to the constructor), e.g. only triangles facing a given way.
    template <class Accept>
    Hit closest_if(const Vec3& p, Accept&& accept, double max_dist2 = std::numeric_limits<double>::infinity()) const {
        Hit best;
        best.dist2 = max_dist2;
        if (nodes_.empty()) return best;
        uint32_t stack[64];
        int top = 0;
        stack[top++] = 0;
        while (top) {
            const Node& nd = nodes_[stack[--top]];
            if (box_dist2(nd, p) >= best.dist2) continue;
            if (nd.count) {
                for (uint32_t i = nd.first; i < nd.first + nd.count; ++i) {
                    if (!accept(order_[i])) continue;
                    double u, v;
                    const auto& t = corners_[i];
                    Vec3 q = closest_on_triangle(p, t[0], t[1], t[2], u, v);
                    double d2 = (q - p).sqrnorm();
                    if (d2 < best.dist2) best = {d2, order_[i], q, u, v};
                }
                continue;
            }
            // Visit the nearer child first (pushed last).
            uint32_t l = nd.first, r = nd.first + 1;
            double dl = box_dist2(nodes_[l], p), dr = box_dist2(nodes_[r], p);
            if (dl < dr) std::swap(l, r), std::swap(dl, dr);
            if (dl < best.dist2) stack[top++] = l;
            if (dr < best.dist2) stack[top++] = r;
        }
        return best;
    }

private:
    static constexpr uint32_t kLeaf = 4;
    struct Node {
        Vec3 lo, hi;
        uint32_t first = 0;  // leaf: first triangle (tree order); inner: index of the left child (right = +1)
        uint32_t count = 0;  // leaf: number of triangles; inner: 0
    };

    static double box_dist2(const Node& nd, const Vec3& p) {
        double d = 0;
        for (int k = 0; k < 3; ++k) {
            double e = std::max({nd.lo[k] - p[k], 0.0, p[k] - nd.hi[k]});
            d += e * e;
        }
        return d;
    }

    // Fills node `id` for triangles order_[b, e): median split along the
    // longest axis of the centroids' box; depth stays near log2(n / kLeaf).
    void split(uint32_t id, uint32_t b, uint32_t e) {
        Vec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
        Vec3 clo = lo, chi = hi;
        for (uint32_t i = b; i < e; ++i) {
            for (const Vec3& q : corners_[size_t(order_[i])]) lo.minimize(q), hi.maximize(q);
            clo.minimize(centroids_[size_t(order_[i])]), chi.maximize(centroids_[size_t(order_[i])]);
        }
        nodes_[id].lo = lo, nodes_[id].hi = hi;
        if (e - b <= kLeaf) {
            nodes_[id].first = b, nodes_[id].count = e - b;
            return;
        }
        const Vec3 ext = chi - clo;
        const int axis = ext[0] >= ext[1] && ext[0] >= ext[2] ? 0 : ext[1] >= ext[2] ? 1 : 2;
        const uint32_t mid = b + (e - b) / 2;
        std::nth_element(order_.begin() + b, order_.begin() + mid, order_.begin() + e,
                         [&](int32_t x, int32_t y) { return centroids_[size_t(x)][axis] < centroids_[size_t(y)][axis]; });
        // Children are allocated as a pair, so the right one is left + 1.
        const uint32_t left = uint32_t(nodes_.size());
        nodes_.emplace_back(), nodes_.emplace_back();
        nodes_[id].first = left, nodes_[id].count = 0;
        split(left, b, mid);
        split(left + 1, mid, e);
    }

    std::vector<std::array<Vec3, 3>> corners_;
    std::vector<int32_t> order_;
    std::vector<Vec3> centroids_;
    std::vector<Node> nodes_;
};

// A mesh's faces as triangles (polygons as fans around their first vertex)
// with their positions, for TriangleTree and sampling.
struct TriangleSoup {
    std::vector<Vec3> points;                   // all vertices of the mesh, by index
    std::vector<std::array<int32_t, 3>> tris;   // vertex indices
    std::vector<int32_t> tri_face;              // the face each triangle comes from
};

template <class Mesh>
TriangleSoup triangle_soup(const Mesh& m) {
    TriangleSoup s;
    s.points.resize(m.n_vertices());
    for (auto vh : m.vertices()) s.points[size_t(vh.idx())] = m.point(vh);
    s.tris.reserve(m.n_faces());
    for (auto fh : m.faces()) {
        int32_t first = -1, prev = -1;
        for (auto vh : m.fv_range(fh)) {
            if (first < 0) first = vh.idx();
            else if (prev != first) s.tris.push_back({first, prev, vh.idx()}), s.tri_face.push_back(fh.idx());
            prev = vh.idx();
        }
    }
    return s;
}

}  // namespace of::algo
