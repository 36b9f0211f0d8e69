#include "openflipper/types/mesh_info.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "openflipper/types/union_find.h"

namespace of {

namespace {

struct EdgeUse {
    uint64_t key;   // (min << 32) | max
    uint32_t face;
    bool ascending;  // the face runs the edge from min to max
};

uint64_t edge_key(uint32_t a, uint32_t b) { return (uint64_t(std::min(a, b)) << 32) | std::max(a, b); }

}  // namespace

MeshInfo compute_mesh_info(const MeshArrays& a) {
    MeshInfo info;
    const size_t nv = a.n_vertices(), nf = a.n_faces();
    info.vertices = nv;
    info.faces = nf;
    for (size_t v = 0; v < nv; ++v)
        for (int k = 0; k < 3; ++k) {
            double x = a.points[3 * v + k];
            if (v == 0 || x < info.bbox_min[k]) info.bbox_min[k] = x;
            if (v == 0 || x > info.bbox_max[k]) info.bbox_max[k] = x;
        }

    // Area and signed volume by fan triangulation of each face.
    double volume6 = 0;
    auto P = [&](uint32_t i) { return &a.points[3 * size_t(i)]; };
    std::vector<EdgeUse> uses;
    uses.reserve(a.face_indices.size());
    std::vector<uint8_t> referenced(nv, 0);
    for (size_t f = 0; f < nf; ++f) {
        const uint32_t* idx = &a.face_indices[a.face_offsets[f]];
        size_t n = a.face_offsets[f + 1] - a.face_offsets[f];
        for (size_t k = 0; k < n; ++k) {
            referenced[idx[k]] = 1;
            uses.push_back({edge_key(idx[k], idx[(k + 1) % n]), uint32_t(f), idx[k] < idx[(k + 1) % n]});
        }
        for (size_t k = 1; k + 1 < n; ++k) {
            const double *p0 = P(idx[0]), *p1 = P(idx[k]), *p2 = P(idx[k + 1]);
            double u[3] = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]};
            double w[3] = {p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]};
            double c[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
            info.area += 0.5 * std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
            volume6 += p0[0] * (p1[1] * p2[2] - p1[2] * p2[1]) - p0[1] * (p1[0] * p2[2] - p1[2] * p2[0]) +
                       p0[2] * (p1[0] * p2[1] - p1[1] * p2[0]);
        }
    }
    info.unreferenced_vertices = size_t(std::count(referenced.begin(), referenced.end(), 0));

    std::sort(uses.begin(), uses.end(), [](const EdgeUse& x, const EdgeUse& y) {
        return x.key != y.key ? x.key < y.key : x.face < y.face;
    });
    UnionFind faces(nf), boundary(nv);
    std::vector<uint8_t> on_boundary(nv, 0), misoriented(nv, 0);
    size_t boundary_edges = 0;
    // Per-vertex fans: faces around a vertex joined through edges at that
    // vertex. Collect (vertex, face_a, face_b) joins, then count fans.
    std::vector<std::array<uint32_t, 3>> fan_joins;
    for (size_t i = 0; i < uses.size();) {
        size_t j = i;
        while (j < uses.size() && uses[j].key == uses[i].key) ++j;
        size_t count = j - i;
        ++info.edges;
        uint32_t v0 = uint32_t(uses[i].key >> 32), v1 = uint32_t(uses[i].key & 0xffffffffu);
        if (count == 1) {
            ++boundary_edges;
            boundary.unite(v0, v1);
            on_boundary[v0] = on_boundary[v1] = 1;
        }
        if (count > 2) ++info.non_manifold_edges;
        for (size_t k = i + 1; k < j; ++k) faces.unite(uses[i].face, uses[k].face);
        if (count == 2 && uses[i].ascending == uses[i + 1].ascending) misoriented[v0] = misoriented[v1] = 1;
        if (count == 2) {
            fan_joins.push_back({v0, uses[i].face, uses[i + 1].face});
            fan_joins.push_back({v1, uses[i].face, uses[i + 1].face});
        }
        i = j;
    }

    // Components: faces sharing a vertex are connected.
    std::vector<int64_t> first_face(nv, -1);
    for (size_t f = 0; f < nf; ++f)
        for (uint32_t k = a.face_offsets[f]; k < a.face_offsets[f + 1]; ++k) {
            uint32_t v = a.face_indices[k];
            if (first_face[v] < 0) first_face[v] = int64_t(f);
            else faces.unite(uint32_t(first_face[v]), uint32_t(f));
        }
    for (size_t f = 0; f < nf; ++f) info.components += faces.find(uint32_t(f)) == f;
    for (size_t v = 0; v < nv; ++v) info.boundary_loops += on_boundary[v] && boundary.find(uint32_t(v)) == v;

    // Non-manifold vertices: more than one fan of faces around the vertex.
    // Fans = (faces at v) - (successful joins of distinct fans at v).
    std::vector<uint32_t> face_count(nv, 0);
    for (uint32_t v : a.face_indices) ++face_count[v];
    std::sort(fan_joins.begin(), fan_joins.end());
    std::vector<uint32_t> fans(face_count);
    {
        // Union-find over faces, local to each vertex: reuse a map from face
        // id to a slot, reset per vertex.
        std::vector<uint32_t> local_parent;
        std::vector<std::pair<uint32_t, uint32_t>> slots;
        auto local_find = [&](uint32_t x) {
            while (local_parent[x] != x) x = local_parent[x] = local_parent[local_parent[x]];
            return x;
        };
        for (size_t i = 0; i < fan_joins.size();) {
            uint32_t v = fan_joins[i][0];
            size_t j = i;
            slots.clear();
            while (j < fan_joins.size() && fan_joins[j][0] == v) {
                slots.push_back({fan_joins[j][1], 0});
                slots.push_back({fan_joins[j][2], 0});
                ++j;
            }
            std::sort(slots.begin(), slots.end());
            slots.erase(std::unique(slots.begin(), slots.end()), slots.end());
            local_parent.resize(slots.size());
            std::iota(local_parent.begin(), local_parent.end(), 0u);
            auto slot = [&](uint32_t face) {
                return uint32_t(std::lower_bound(slots.begin(), slots.end(), std::make_pair(face, 0u)) - slots.begin());
            };
            for (size_t k = i; k < j; ++k) {
                uint32_t x = local_find(slot(fan_joins[k][1])), y = local_find(slot(fan_joins[k][2]));
                if (x != y) {
                    local_parent[x] = y;
                    --fans[v];
                }
            }
            i = j;
        }
    }
    for (size_t v = 0; v < nv; ++v) info.non_manifold_vertices += fans[v] > 1 || misoriented[v];

    const bool manifold = info.non_manifold_edges == 0 && info.non_manifold_vertices == 0;
    if (manifold && boundary_edges == 0 && nf > 0) info.volume = std::abs(volume6) / 6.0;
    long long chi = (long long)(nv - info.unreferenced_vertices) - (long long)info.edges + (long long)nf;
    long long twice_genus = 2 * (long long)info.components - chi - (long long)info.boundary_loops;
    if (manifold && nf > 0 && twice_genus >= 0 && twice_genus % 2 == 0) info.genus = int(twice_genus / 2);
    return info;
}

}  // namespace of
