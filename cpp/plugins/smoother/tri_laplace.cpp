#include "openflipper/plugins/smoother/tri_laplace.h"

#include "openflipper/plugins/smoother/one_ring.h"
#include "openflipper/types/mesh_normals.h"
#include "openflipper/types/parallel_chunks.h"

#include <vector>

namespace of::smooth {

using V3 = TriMesh::Point;

namespace {

using VH = TriMesh::VertexHandle;

constexpr size_t kMinItems = 1 << 13;  // per chunk: below this, threads cost more than they save

std::vector<uint8_t> active_vertices(const TriMesh& m, bool skip_features) {
    bool any_selected = false;
    for (auto v : m.vertices()) any_selected = any_selected || m.status(v).selected();
    std::vector<uint8_t> active(m.n_vertices(), 0), near_boundary(m.n_vertices(), 0);
    for (auto v : m.vertices()) {
        bool a = (!any_selected || m.status(v).selected()) && !m.is_boundary(v) && !m.status(v).locked();
        if (skip_features) {
            a = a && !m.status(v).feature();
            for (auto e : m.ve_range(v)) a = a && !m.status(e).feature();
        }
        active[size_t(v.idx())] = a;
        near_boundary[size_t(v.idx())] = m.is_boundary(v);
    }
    // Two rings next to the boundary stay, so L^3 sees a fixed border.
    for (int ring = 0; ring < 2; ++ring) {
        std::vector<uint8_t> next = near_boundary;
        for (auto v : m.vertices())
            if (near_boundary[size_t(v.idx())])
                for (auto w : m.vv_range(v)) next[size_t(w.idx())] = 1;
        near_boundary.swap(next);
    }
    for (size_t i = 0; i < active.size(); ++i) active[i] = active[i] && !near_boundary[i];
    return active;
}

}  // namespace

TriLaplace::TriLaplace(TriMesh& mesh, Component component, bool skip_features)
    : mesh_(mesh), component_(component), active_(active_vertices(mesh, skip_features)) {
    OneRings rings = gather_one_rings(mesh_, false);
    ring_begin_ = std::move(rings.begin);
    ring_ = std::move(rings.vertex);
}

// Uniform umbrella of a per-vertex field: mean of the neighbours - self
// (each vertex on its own: parallel, same bits as serial).
std::vector<V3> TriLaplace::umbrella(const std::vector<V3>& x) const {
    std::vector<V3> out(x.size(), V3(0, 0, 0));
    detail::parallel_chunks(mesh_.n_vertices(), kMinItems, 4, [&](size_t, size_t b, size_t e) {
        for (size_t i = b; i < e; ++i) {
            if (mesh_.status(VH(int(i))).deleted()) continue;
            V3 s(0, 0, 0);
            const uint32_t n = ring_begin_[i + 1] - ring_begin_[i];
            for (uint32_t k = ring_begin_[i]; k < ring_begin_[i + 1]; ++k) s += x[size_t(ring_[k])];
            if (n) out[i] = s / double(n) - x[i];
        }
    });
    return out;
}

void TriLaplace::step() {
    TriMesh& m = mesh_;
    update_normals_parallel(m);  // OpenMesh's update_face_normals + update_vertex_normals, same bits
    const std::vector<V3> p(m.points(), m.points() + m.n_vertices());
    const std::vector<V3> l3 = umbrella(umbrella(umbrella(p)));
    detail::parallel_chunks(m.n_vertices(), kMinItems, 4, [&](size_t, size_t b, size_t e) {
        for (size_t i = b; i < e; ++i) {
            const VH v{int(i)};
            if (!active_[i] || m.status(v).deleted()) continue;
            V3 d = 0.2 * l3[i];
            const V3 n = m.normal(v);
            if (component_ == Component::Tangential) d -= n * OpenMesh::dot(d, n);
            else if (component_ == Component::Normal) d = n * OpenMesh::dot(d, n);
            m.set_point(v, m.point(v) + d);
        }
    });
}

}  // namespace of::smooth
