#include "openflipper/plugins/smoother/jacobi_laplace.h"

#include "openflipper/plugins/smoother/one_ring.h"
#include "openflipper/types/mesh_normals.h"
#include "openflipper/types/parallel_chunks.h"

#include <algorithm>
#include <cmath>

// Every expression below is OpenMesh's (SmootherT_impl.hh,
// LaplaceSmootherT_impl.hh, JacobiLaplaceSmootherT_impl.hh), operation for
// operation on the same Vec3d type: reordering one sum would change bits.

namespace of::smooth {

namespace {

using Point = TriMesh::Point;
using VH = TriMesh::VertexHandle;

constexpr size_t kMinItems = 1 << 13;  // per chunk: below this, threads cost more than they save

// LaplaceSmootherT::compute_weights(CotWeighting) for one edge; also its
// value on boundary edges, whose "opposite corner" there is the next
// boundary vertex (C1 umbrellas of boundary vertices use it).
double cot_weight(const TriMesh& m, TriMesh::EdgeHandle e) {
    const double lb = -1.0, ub = 1.0;
    double weight = 0.0;
    const auto heh0 = m.halfedge_handle(e, 0), heh1 = m.halfedge_handle(e, 1);
    const Point& p0 = m.point(m.to_vertex_handle(heh0));
    const Point& p1 = m.point(m.to_vertex_handle(heh1));
    for (const auto heh : {heh0, heh1}) {
        const Point& p2 = m.point(m.to_vertex_handle(m.next_halfedge_handle(heh)));
        Point d0 = (p0 - p2), d1 = (p1 - p2);
        d0.normalize();
        d1.normalize();
        weight += 1.0 / std::tan(std::acos(std::max(lb, std::min(ub, OpenMesh::dot(d0, d1)))));
    }
    return weight;
}

// SmootherT::set_active_vertices.
std::vector<int> active_vertices(const TriMesh& m, bool c1, bool skip_features) {
    const size_t n = m.n_vertices();
    bool nothing_selected = true;
    for (size_t v = 0; v < n && nothing_selected; ++v) nothing_selected = !m.status(VH(int(v))).selected();
    std::vector<uint8_t> active(n);
    detail::parallel_chunks(n, kMinItems, 4, [&](size_t, size_t b, size_t e) {
        for (size_t i = b; i < e; ++i) {
            const VH v{int(i)};
            bool a = (nothing_selected || m.status(v).selected()) && !m.is_boundary(v) && !m.status(v).locked();
            if (skip_features) {
                a = a && !m.status(v).feature();
                for (const auto h : m.voh_range(v)) {
                    const auto f1 = m.face_handle(h), f2 = m.face_handle(m.opposite_halfedge_handle(h));
                    if (m.status(m.edge_handle(h)).feature() || (f1.is_valid() && m.status(f1).feature()) ||
                        (f2.is_valid() && m.status(f2).feature()))
                        a = false;
                }
            }
            active[i] = a;
        }
    });
    if (c1)  // one ring next to the boundary stays too (serial, as OpenMesh: few vertices)
        for (size_t i = 0; i < n; ++i)
            if (m.is_boundary(VH(int(i))))
                for (const auto w : m.vv_range(VH(int(i)))) active[size_t(w.idx())] = 0;
    std::vector<int> list;
    for (size_t i = 0; i < n; ++i)
        if (active[i]) list.push_back(int(i));
    return list;
}

}  // namespace

JacobiLaplace::JacobiLaplace(TriMesh& mesh, Component component, bool c1, bool skip_features, double tolerance)
    : mesh_(mesh), component_(component), c1_(c1), tolerance_(tolerance) {
    TriMesh& m = mesh_;
    const size_t n = m.n_vertices();
    active_ = active_vertices(m, c1, skip_features);
    const size_t na = active_.size();

    // SmootherT::initialize's points and normals, where they are used.
    if (component_ == Component::Tangential || tolerance_ >= 0.0) {
        m.request_face_normals();
        m.request_vertex_normals();
        update_normals_parallel(m);
        orig_point_.resize(na);
        orig_normal_.resize(na);
        detail::parallel_chunks(na, kMinItems, 4, [&](size_t, size_t b, size_t e) {
            for (size_t i = b; i < e; ++i) {
                orig_point_[i] = m.point(VH(active_[i]));
                orig_normal_[i] = m.normal(VH(active_[i]));
            }
        });
        m.release_vertex_normals();
        m.release_face_normals();
    }

    // Edge weights: LaplaceSmootherT::initialize's choice.
    const bool cot = component_ == Component::Normal;
    OneRings rings = gather_one_rings(m, cot);
    ring_begin_ = std::move(rings.begin);
    ring_ = std::move(rings.vertex);
    const std::vector<int>& ring_edge = rings.edge;
    std::vector<double> edge_weight;
    if (cot) {
        edge_weight.resize(m.n_edges());
        detail::parallel_chunks(m.n_edges(), kMinItems, 4, [&](size_t, size_t b, size_t e) {
            for (size_t i = b; i < e; ++i) edge_weight[i] = cot_weight(m, TriMesh::EdgeHandle(int(i)));
        });
        ring_weight_.resize(ring_.size());
        detail::parallel_chunks(ring_.size(), kMinItems, 4, [&](size_t, size_t b, size_t e) {
            for (size_t k = b; k < e; ++k) ring_weight_[k] = edge_weight[size_t(ring_edge[k])];
        });
    }

    // Vertex weights: OpenMesh sums the edge weights edge by edge, in edge
    // order (serial here too: the order fixes the cotangent sums' bits);
    // uniform sums are exact counts.
    vertex_weight_.assign(n, 0.0);
    if (cot) {
        for (size_t i = 0; i < m.n_edges(); ++i) {
            const TriMesh::EdgeHandle e{int(i)};
            vertex_weight_[size_t(m.to_vertex_handle(m.halfedge_handle(e, 0)).idx())] += edge_weight[i];
            vertex_weight_[size_t(m.to_vertex_handle(m.halfedge_handle(e, 1)).idx())] += edge_weight[i];
        }
    } else {
        for (size_t v = 0; v < n; ++v) vertex_weight_[v] = double(ring_begin_[v + 1] - ring_begin_[v]);
    }
    for (auto& w : vertex_weight_)
        if (w) w = 1.0 / w;

    // C1's diagonal depends on the weights only: computed once.
    if (c1_) {
        inv_diag_.resize(na);
        has_diag_.resize(na);
        detail::parallel_chunks(na, kMinItems, 4, [&](size_t, size_t b, size_t e) {
            for (size_t i = b; i < e; ++i) {
                const size_t v = size_t(active_[i]);
                double diag = 0.0;
                for (uint32_t k = ring_begin_[v]; k < ring_begin_[v + 1]; ++k) {
                    const double w = cot ? ring_weight_[k] : 1.0;
                    diag += (w * vertex_weight_[size_t(ring_[k])] + 1.0) * w;
                }
                diag *= vertex_weight_[v];
                has_diag_[i] = diag != 0;  // OpenMesh's `if (diag)`: true for NaN too
                inv_diag_[i] = has_diag_[i] ? 1.0 / diag : 0.0;
            }
        });
        umbrella_.resize(n);
    }
}

void JacobiLaplace::smooth(unsigned n, const std::function<void(unsigned)>& before_each) {
    if (active_.empty() || n == 0) return;
    Point* points = &mesh_.point(VH(0));
    // The second buffer starts as the points: inactive vertices are never
    // written, so both buffers keep their (fixed) positions.
    buffer_.assign(points, points + mesh_.n_vertices());
    Point *src = points, *dst = buffer_.data();
    try {
        for (unsigned i = 0; i < n; ++i) {
            if (before_each) before_each(i);
            iterate(src, dst);
            std::swap(src, dst);
        }
    } catch (...) {
        if (src != points) copy_active(src, points);
        throw;
    }
    if (src != points) copy_active(src, points);
}

void JacobiLaplace::copy_active(const Point* src, Point* dst) const {
    detail::parallel_chunks(active_.size(), kMinItems, 4, [&](size_t, size_t b, size_t e) {
        for (size_t i = b; i < e; ++i) dst[active_[i]] = src[active_[i]];
    });
}

void JacobiLaplace::iterate(const Point* P, Point* out) {
    const int* ring = ring_.data();
    const uint32_t* rb = ring_begin_.data();
    const double* rw = ring_weight_.empty() ? nullptr : ring_weight_.data();
    const double* vw = vertex_weight_.data();

    if (c1_)  // JacobiLaplaceSmootherT::compute_new_positions_C1, 1st pass: every vertex
        detail::parallel_chunks(mesh_.n_vertices(), kMinItems, 4, [&](size_t, size_t b, size_t e) {
            for (size_t v = b; v < e; ++v) {
                Point u(0, 0, 0);
                if (rw)
                    for (uint32_t k = rb[v]; k < rb[v + 1]; ++k) u -= P[ring[k]] * rw[k];
                else
                    for (uint32_t k = rb[v]; k < rb[v + 1]; ++k) u -= P[ring[k]];  // x * 1.0 == x
                u *= vw[v];
                u += P[v];
                umbrella_[v] = u;
            }
        });

    // New positions, then SmootherT's projection or error check (each only
    // reads the vertex's own new position, so one pass does it all), written
    // to the other buffer: OpenMesh's move_points.
    const bool tangential = component_ == Component::Tangential, check = !tangential && tolerance_ >= 0.0;
    const double tol = tolerance_;
    detail::parallel_chunks(active_.size(), kMinItems, 4, [&](size_t, size_t b, size_t e) {
        for (size_t i = b; i < e; ++i) {
            const size_t v = size_t(active_[i]);
            Point p = P[v];
            if (!c1_) {  // compute_new_positions_C0
                Point u(0, 0, 0);
                if (rw)
                    for (uint32_t k = rb[v]; k < rb[v + 1]; ++k) u += P[ring[k]] * rw[k];
                else
                    for (uint32_t k = rb[v]; k < rb[v + 1]; ++k) u += P[ring[k]];
                u *= vw[v];
                u -= P[v];
                u *= 0.5;
                p += u;
            } else {  // compute_new_positions_C1, 2nd pass
                Point uu(0, 0, 0);
                for (uint32_t k = rb[v]; k < rb[v + 1]; ++k) uu -= umbrella_[size_t(ring[k])];
                uu *= vw[v];
                uu += umbrella_[v];
                if (has_diag_[i]) uu *= inv_diag_[i];
                uu *= 0.25;
                p -= uu;
            }
            if (tangential) {  // project_to_tangent_plane
                const Point& o = orig_point_[i];
                Point t = p - o, nrm = orig_normal_[i];
                nrm *= OpenMesh::dot(t, nrm);
                t -= nrm;
                t += o;
                p = t;
            } else if (check) {  // local_error_check
                const Point& o = orig_point_[i];
                Point t = p - o;
                const double s = std::fabs(OpenMesh::dot(t, orig_normal_[i]));
                if (s > tol) {
                    t *= (tol / s);
                    t += o;
                    p = t;
                }
            }
            out[v] = p;
        }
    });
}

}  // namespace of::smooth
