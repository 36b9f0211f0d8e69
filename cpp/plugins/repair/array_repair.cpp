#include "openflipper/plugins/repair/array_repair.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "openflipper/types/union_find.h"

namespace of::repair {

namespace {

struct CellHash {
    size_t operator()(const std::array<int64_t, 3>& c) const {
        return size_t(c[0] * 73856093) ^ size_t(c[1] * 19349663) ^ size_t(c[2] * 83492791);
    }
};

template <class Rows>  // a std::vector or a PointBuffer
void keep_rows(Rows& v, size_t width, const std::vector<uint8_t>& keep) {
    if (v.empty()) return;
    size_t out = 0;
    for (size_t i = 0; i < keep.size(); ++i)
        if (keep[i]) std::copy_n(v.begin() + std::ptrdiff_t(i * width), width, v.begin() + std::ptrdiff_t(out++ * width));
    v.resize(out * width);
}

// The face's vertex cycle rotated to start at its smallest index, and the
// direction-free key (smallest, then its lower neighbour first).
std::vector<uint32_t> face_key(const uint32_t* f, size_t k) {
    size_t m = size_t(std::min_element(f, f + k) - f);
    std::vector<uint32_t> fwd(k), bwd(k);
    for (size_t i = 0; i < k; ++i) fwd[i] = f[(m + i) % k], bwd[i] = f[(m + k - i) % k];
    return std::min(fwd, bwd);
}

struct KeyHash {
    size_t operator()(const std::vector<uint32_t>& k) const {
        size_t h = k.size();
        for (uint32_t x : k) h = h * 1000003u ^ x;
        return h;
    }
};

}  // namespace

MergeResult merge_duplicate_vertices(MeshArrays& a, double tolerance) {
    const size_t nv = a.n_vertices();
    UnionFind uf(nv);
    const double* P = a.points.data();
    if (tolerance <= 0) {
        // Equal coordinates: a hash on the exact bits (-0.0 and 0.0 made equal).
        struct Key {
            double x, y, z;
            bool operator==(const Key& o) const { return x == o.x && y == o.y && z == o.z; }
        };
        struct H {
            size_t operator()(const Key& k) const {
                return std::hash<double>()(k.x + 0.0) ^ (std::hash<double>()(k.y + 0.0) * 31) ^ (std::hash<double>()(k.z + 0.0) * 131);
            }
        };
        std::unordered_map<Key, uint32_t, H> first;
        first.reserve(nv);
        for (uint32_t v = 0; v < nv; ++v) {
            auto [it, fresh] = first.try_emplace(Key{P[3 * v], P[3 * v + 1], P[3 * v + 2]}, v);
            if (!fresh) uf.unite(it->second, v);
        }
    } else {
        // A grid of cells of the tolerance's size: close pairs lie in neighbouring cells.
        std::unordered_map<std::array<int64_t, 3>, std::vector<uint32_t>, CellHash> grid;
        grid.reserve(nv);
        auto cell = [&](uint32_t v) {
            return std::array<int64_t, 3>{int64_t(std::floor(P[3 * v] / tolerance)), int64_t(std::floor(P[3 * v + 1] / tolerance)),
                                          int64_t(std::floor(P[3 * v + 2] / tolerance))};
        };
        const double t2 = tolerance * tolerance;
        for (uint32_t v = 0; v < nv; ++v) {
            auto c = cell(v);
            for (int dx = -1; dx <= 1; ++dx)
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dz = -1; dz <= 1; ++dz) {
                        auto it = grid.find({c[0] + dx, c[1] + dy, c[2] + dz});
                        if (it == grid.end()) continue;
                        for (uint32_t w : it->second) {
                            double d0 = P[3 * v] - P[3 * w], d1 = P[3 * v + 1] - P[3 * w + 1], d2 = P[3 * v + 2] - P[3 * w + 2];
                            if (d0 * d0 + d1 * d1 + d2 * d2 < t2) uf.unite(v, w);
                        }
                    }
            grid[c].push_back(v);
        }
    }
    // Renumber: the kept vertices (roots) in their order.
    std::vector<uint8_t> keep(nv, 0);
    std::vector<uint32_t> new_index(nv, 0);
    MergeResult r;
    uint32_t next = 0;
    for (uint32_t v = 0; v < nv; ++v)
        if (uf.find(v) == v) keep[v] = 1, new_index[v] = next++;
        else ++r.merged_vertices;
    for (uint32_t v = 0; v < nv; ++v) new_index[v] = new_index[uf.find(v)];

    // Faces: remap, drop repeated consecutive corners, then faces with < 3
    // distinct corners and duplicates of an earlier face (either direction).
    IndexBuffer offsets{0}, indices;
    std::vector<float> corner_uv;  // the kept corners' texcoords, when the mesh has them
    const bool has_corner_uv = !a.corner_texcoords.empty();
    std::vector<uint8_t> keep_face(a.n_faces(), 0);
    std::unordered_map<std::vector<uint32_t>, uint32_t, KeyHash> seen;
    for (size_t f = 0; f < a.n_faces(); ++f) {
        std::vector<uint32_t> c, from;  // from: each kept corner's input corner
        for (uint32_t i = a.face_offsets[f]; i < a.face_offsets[f + 1]; ++i) {
            uint32_t v = new_index[a.face_indices[i]];
            if (c.empty() || c.back() != v) c.push_back(v), from.push_back(i);
        }
        while (c.size() > 1 && c.front() == c.back()) c.pop_back(), from.pop_back();
        std::vector<uint32_t> sorted = c;
        std::sort(sorted.begin(), sorted.end());
        bool distinct = std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end();
        if (c.size() < 3 || !distinct || !seen.emplace(face_key(c.data(), c.size()), uint32_t(f)).second) {
            ++r.removed_faces;
            continue;
        }
        keep_face[f] = 1;
        indices.insert(indices.end(), c.begin(), c.end());
        if (has_corner_uv)
            for (uint32_t i : from) corner_uv.insert(corner_uv.end(), {a.corner_texcoords[2 * i], a.corner_texcoords[2 * i + 1]});
        offsets.push_back(uint32_t(indices.size()));
    }
    keep_rows(a.points, 3, keep);
    keep_rows(a.vertex_normals, 3, keep);
    keep_rows(a.vertex_colors, 4, keep);
    keep_rows(a.vertex_texcoords, 2, keep);
    keep_rows(a.face_colors, 4, keep_face);
    a.face_indices = std::move(indices);
    a.face_offsets = offsets.size() > 1 ? std::move(offsets) : IndexBuffer{};
    a.corner_texcoords = std::move(corner_uv);
    return r;
}

OrientResult orient_faces(MeshArrays& a, bool outward) {
    const size_t nf = a.n_faces();
    // Undirected edge -> the faces using it, with the direction they use it in.
    struct Use {
        uint32_t face;
        bool forward;  // traverses (lo, hi)
    };
    std::unordered_map<uint64_t, std::vector<Use>> edges;
    edges.reserve(a.face_indices.size());
    auto edge_key = [](uint32_t x, uint32_t y) { return (uint64_t(std::min(x, y)) << 32) | std::max(x, y); };
    auto for_edges = [&](size_t f, auto&& fn) {
        uint32_t b = a.face_offsets[f], e = a.face_offsets[f + 1];
        for (uint32_t i = b; i < e; ++i) {
            uint32_t x = a.face_indices[i], y = a.face_indices[i + 1 < e ? i + 1 : b];
            fn(x, y);
        }
    };
    for (size_t f = 0; f < nf; ++f)
        for_edges(f, [&](uint32_t x, uint32_t y) { edges[edge_key(x, y)].push_back({uint32_t(f), x < y}); });

    std::vector<int8_t> flip(nf, -1);  // -1 unvisited, 0 keep, 1 flip
    std::vector<uint32_t> queue, component;
    OrientResult r;
    const double* P = a.points.data();
    for (size_t seed = 0; seed < nf; ++seed) {
        if (flip[seed] >= 0) continue;
        ++r.components;
        flip[seed] = 0;
        queue.assign(1, uint32_t(seed));
        component.clear();
        bool closed = true;
        for (size_t q = 0; q < queue.size(); ++q) {
            uint32_t f = queue[q];
            component.push_back(f);
            for_edges(f, [&](uint32_t x, uint32_t y) {
                const auto& uses = edges[edge_key(x, y)];
                if (uses.size() != 2) {  // boundary or non-manifold: no propagation across
                    closed = false;
                    return;
                }
                const Use& me = uses[0].face == f ? uses[0] : uses[1];
                const Use& other = uses[0].face == f ? uses[1] : uses[0];
                if (other.face == f) return;
                // Consistent when the two (as they will end up) traverse the edge in opposite directions.
                bool my_dir = me.forward != bool(flip[f]);
                int8_t want = int8_t(other.forward == my_dir);
                if (flip[other.face] < 0) flip[other.face] = want, queue.push_back(other.face);
            });
        }
        if (outward && closed) {
            double vol = 0;  // signed volume of the fans, as the faces will be oriented
            for (uint32_t f : component) {
                uint32_t b = a.face_offsets[f], e = a.face_offsets[f + 1];
                const double* p0 = P + 3 * a.face_indices[b];
                for (uint32_t i = b + 1; i + 1 < e; ++i) {
                    const double* p1 = P + 3 * a.face_indices[i];
                    const double* p2 = P + 3 * a.face_indices[i + 1];
                    double det = p0[0] * (p1[1] * p2[2] - p1[2] * p2[1]) - p0[1] * (p1[0] * p2[2] - p1[2] * p2[0]) +
                                 p0[2] * (p1[0] * p2[1] - p1[1] * p2[0]);
                    vol += flip[f] ? -det : det;
                }
            }
            if (vol < 0)
                for (uint32_t f : component) flip[f] = int8_t(1 - flip[f]);
        }
    }
    for (size_t f = 0; f < nf; ++f) {
        if (!flip[f]) continue;
        ++r.flipped_faces;
        std::reverse(a.face_indices.begin() + a.face_offsets[f], a.face_indices.begin() + a.face_offsets[f + 1]);
        if (!a.corner_texcoords.empty())  // the corners' (u, v) pairs go with them
            for (size_t i = a.face_offsets[f], j = a.face_offsets[f + 1] - 1; i < j; ++i, --j) {
                std::swap(a.corner_texcoords[2 * i], a.corner_texcoords[2 * j]);
                std::swap(a.corner_texcoords[2 * i + 1], a.corner_texcoords[2 * j + 1]);
            }
    }
    return r;
}

}  // namespace of::repair
