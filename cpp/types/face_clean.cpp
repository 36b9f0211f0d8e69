#include "openflipper/types/face_clean.h"

#include <algorithm>
#include <atomic>

#include "openflipper/types/parallel_chunks.h"

namespace of {

namespace {

bool has_repeats(std::vector<uint32_t> v) {
    std::sort(v.begin(), v.end());
    return std::adjacent_find(v.begin(), v.end()) != v.end();
}

}  // namespace

FaceFacts scan_faces(const MeshArrays& a) {
    const size_t nf = a.n_faces();
    const uint32_t* t = a.face_indices.data();
    const uint32_t* o = a.face_offsets.data();
    const bool triangle_sized = a.face_indices.size() == 3 * nf;
    std::atomic<uint32_t> top{0};
    std::atomic<bool> triangles{triangle_sized}, distinct{nf > 0};
    detail::parallel_chunks(triangle_sized ? nf : a.face_indices.size(), 1 << 18, 1, [&](size_t, size_t b, size_t e) {
        uint32_t m = 0;
        bool tri = true, ok = true;  // no early exits: the loops vectorize
        if (triangle_sized) {
            for (size_t f = b; f < e; ++f) {
                const uint32_t x = t[3 * f], y = t[3 * f + 1], z = t[3 * f + 2];
                m = std::max(m, std::max(x, std::max(y, z)));
                tri &= o[f] == 3 * f;
                ok &= (x != y) & (y != z) & (x != z);
            }
        } else {
            for (size_t k = b; k < e; ++k) m = std::max(m, t[k]);
        }
        if (!tri) triangles = false;
        if (!ok) distinct = false;
        for (uint32_t seen = top.load(); m > seen && !top.compare_exchange_weak(seen, m);) {}
    });
    const bool all_triangles = triangles.load();
    return {a.face_indices.empty() || top.load() < a.n_vertices(), all_triangles && distinct.load(), all_triangles};
}

void clean_faces(const MeshArrays& a, const FaceFacts& facts, bool triangulate, size_t* skipped, CleanFaces& c) {
    if (facts.clean_triangles) {
        c.offsets = a.face_offsets.data();
        c.corners = a.face_indices.data();
        c.n = a.n_faces();
        return;
    }
    c.own_offsets.reserve(a.n_faces() + 1);
    c.own_corners.reserve(a.face_indices.size());
    c.own_source.reserve(a.n_faces());
    c.own_corner_source.reserve(a.face_indices.size());
    std::vector<uint32_t> poly, from;  // the cleaned polygon and its input corners
    auto corner = [&](size_t i) {  // poly[i] as the next corner
        c.own_corners.push_back(poly[i]);
        c.own_corner_source.push_back(from[i]);
    };
    auto end_face = [&](size_t n, size_t f) {
        c.own_offsets.push_back(uint32_t(c.own_corners.size()));
        c.own_source.push_back(uint32_t(f));
        c.triangles &= n == 3;
    };
    for (size_t f = 0; f < a.n_faces(); ++f) {
        const uint32_t first = a.face_offsets[f];
        const uint32_t* idx = &a.face_indices[first];
        const size_t n = a.face_offsets[f + 1] - first;
        poly.clear();
        from.clear();
        for (size_t i = 0; i < n; ++i)
            if (poly.empty() || poly.back() != idx[i]) poly.push_back(idx[i]), from.push_back(uint32_t(first + i));
        while (poly.size() > 1 && poly.front() == poly.back()) poly.pop_back(), from.pop_back();
        if (poly.size() < 3 || has_repeats(poly)) {
            if (skipped) ++*skipped;
            continue;
        }
        if (triangulate && poly.size() > 3) {
            for (size_t k = 1; k + 1 < poly.size(); ++k) corner(0), corner(k), corner(k + 1), end_face(3, f);
            continue;
        }
        for (size_t i = 0; i < poly.size(); ++i) corner(i);
        end_face(poly.size(), f);
    }
    c.offsets = c.own_offsets.data();
    c.corners = c.own_corners.data();
    c.n = c.own_offsets.size() - 1;
}

}  // namespace of
