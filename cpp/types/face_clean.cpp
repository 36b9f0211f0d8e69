#include "openflipper/types/face_clean.h"

#include <algorithm>
#include <atomic>
#include <set>
#include <unordered_map>

#include "openflipper/types/parallel_chunks.h"

namespace of {

namespace {

bool has_repeats(std::vector<uint32_t> v) {
    std::sort(v.begin(), v.end());
    return std::adjacent_find(v.begin(), v.end()) != v.end();
}

// The simple polygons of a cyclic polygon that repeats vertices (none twice
// in a row, first != last), as positions into it: a walk keeps a stack of
// corners, and a corner whose vertex is on the stack already closes the
// loop above it, which leaves the stack as a piece. Every piece is a run
// of the polygon's corners closed by one of its edges, so the pieces keep
// its orientation and every corner. Pieces of fewer than 3 corners (an edge
// walked there and back) and repeats of an earlier piece (f 1 2 3 4 1 2 3 4)
// are left out.
std::vector<std::vector<size_t>> split_at_repeats(const std::vector<uint32_t>& poly) {
    std::vector<std::vector<size_t>> pieces;
    std::set<std::vector<uint32_t>> seen;  // each kept piece's vertices, rotated to start at the smallest
    auto emit = [&](std::vector<size_t> piece) {
        if (piece.size() < 3) return;
        std::vector<uint32_t> key;
        for (size_t i : piece) key.push_back(poly[i]);
        std::rotate(key.begin(), std::min_element(key.begin(), key.end()), key.end());
        if (seen.insert(std::move(key)).second) pieces.push_back(std::move(piece));
    };
    std::vector<size_t> stack;
    std::unordered_map<uint32_t, size_t> depth;  // vertex -> its place on the stack
    for (size_t i = 0; i < poly.size(); ++i) {
        const auto at = depth.find(poly[i]);
        if (at == depth.end()) {
            depth.emplace(poly[i], stack.size());
            stack.push_back(i);
            continue;
        }
        const size_t d = at->second;
        emit(std::vector<size_t>(stack.begin() + std::ptrdiff_t(d), stack.end()));
        for (size_t k = d + 1; k < stack.size(); ++k) depth.erase(poly[stack[k]]);
        stack.resize(d + 1);  // the repeated vertex stays for the walk on, as its corner there
        stack[d] = i;
    }
    emit(std::move(stack));
    return pieces;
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

void clean_faces(const MeshArrays& a, const FaceFacts& facts, bool triangulate, LoadRepairs* repairs, CleanFaces& c) {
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
    // The polygon at positions at (into poly) as face(s) of input face f.
    auto add_polygon = [&](const std::vector<size_t>& at, size_t f) {
        if (triangulate && at.size() > 3) {
            for (size_t k = 1; k + 1 < at.size(); ++k) corner(at[0]), corner(at[k]), corner(at[k + 1]), end_face(3, f);
            return;
        }
        for (size_t i : at) corner(i);
        end_face(at.size(), f);
    };
    std::vector<size_t> all;
    for (size_t f = 0; f < a.n_faces(); ++f) {
        const uint32_t first = a.face_offsets[f];
        const uint32_t* idx = &a.face_indices[first];
        const size_t n = a.face_offsets[f + 1] - first;
        poly.clear();
        from.clear();
        for (size_t i = 0; i < n; ++i)
            if (poly.empty() || poly.back() != idx[i]) poly.push_back(idx[i]), from.push_back(uint32_t(first + i));
        while (poly.size() > 1 && poly.front() == poly.back()) poly.pop_back(), from.pop_back();
        if (poly.size() < 3) {
            if (repairs) ++repairs->dropped_faces;
            continue;
        }
        if (has_repeats(poly)) {
            const auto pieces = split_at_repeats(poly);
            if (repairs) ++(pieces.empty() ? repairs->dropped_faces : repairs->split_polygons);
            for (const auto& piece : pieces) add_polygon(piece, f);
            continue;
        }
        all.resize(poly.size());
        for (size_t i = 0; i < all.size(); ++i) all[i] = i;
        add_polygon(all, f);
    }
    c.offsets = c.own_offsets.data();
    c.corners = c.own_corners.data();
    c.n = c.own_offsets.size() - 1;
}

}  // namespace of
