#include "openflipper/types/volume/cell_orientation.h"

#include <algorithm>
#include <atomic>
#include <map>
#include <string>
#include <vector>

#include "openflipper/core/errors.h"
#include "openflipper/types/volume/parallel_util.h"

namespace of::volume {

using detail::parallel_for_each;

namespace {

struct CellFaces {
    const IndexArray& fo;
    const IndexArray& fv;
    size_t size(int32_t f) const { return size_t(fo[size_t(f) + 1] - fo[size_t(f)]); }
    int32_t vertex(int32_t h, size_t i) const {
        const int32_t f = h >> 1;
        const size_t n = size(f);
        return fv[size_t(fo[size_t(f)]) + ((h & 1) ? (n - i) % n : i)];
    }
};

// Whether the half-faces hs close with consistent orientation.
bool consistent(const CellFaces& cf, const int32_t* hs, size_t n) {
    std::vector<std::pair<int32_t, int32_t>> out, back;
    for (size_t k = 0; k < n; ++k) {
        const size_t m = cf.size(hs[k] >> 1);
        for (size_t i = 0; i < m; ++i) {
            const int32_t a = cf.vertex(hs[k], i), b = cf.vertex(hs[k], (i + 1) % m);
            out.emplace_back(a, b), back.emplace_back(b, a);
        }
    }
    std::sort(out.begin(), out.end());
    std::sort(back.begin(), back.end());
    return out == back;
}

bool make_inward(const CellFaces& cf, int32_t* hs, size_t n, const double* P);

// Re-orients cell c's half-faces; false when its faces are not a closed surface.
bool orient(const CellFaces& cf, int32_t* hs, size_t n, const double* P) {
    // Faces around each undirected edge.
    std::map<std::pair<int32_t, int32_t>, std::vector<size_t>> around;
    for (size_t k = 0; k < n; ++k) {
        const size_t m = cf.size(hs[k] >> 1);
        for (size_t i = 0; i < m; ++i) {
            const int32_t a = cf.vertex(hs[k] & ~1, i), b = cf.vertex(hs[k] & ~1, (i + 1) % m);
            around[std::minmax(a, b)].push_back(k);
        }
    }
    for (auto& [e, fs] : around)
        if (fs.size() != 2) return false;
    // Does face k (as stored, side 0) run a -> b?
    const auto runs = [&](size_t k, int32_t a, int32_t b) {
        const int32_t h = hs[k] & ~1;
        const size_t m = cf.size(h >> 1);
        for (size_t i = 0; i < m; ++i)
            if (cf.vertex(h, i) == a && cf.vertex(h, (i + 1) % m) == b) return true;
        return false;
    };
    std::vector<int> flip(n, -1);
    std::vector<size_t> stack;
    for (size_t start = 0; start < n; ++start) {
        if (flip[start] >= 0) continue;
        flip[start] = 0;
        stack.push_back(start);
        while (!stack.empty()) {
            const size_t k = stack.back();
            stack.pop_back();
            for (auto& [e, fs] : around) {
                if (fs[0] != k && fs[1] != k) continue;
                const size_t other = fs[0] == k ? fs[1] : fs[0];
                // Seen from the cell, face k runs a -> b; the other face must run b -> a.
                const bool k_ab = runs(k, e.first, e.second) != bool(flip[k]);
                const int want = (runs(other, e.first, e.second) == k_ab) ? 1 : 0;
                if (flip[other] < 0) {
                    flip[other] = want;
                    stack.push_back(other);
                } else if (flip[other] != want) {
                    return false;  // not orientable (a Moebius-like face set)
                }
            }
        }
    }
    for (size_t k = 0; k < n; ++k) hs[k] = (hs[k] & ~1) | flip[k];
    make_inward(cf, hs, n, P);
    return true;
}

// Turns a consistently oriented cell's half-faces into it (their loops
// give a negative volume by the divergence theorem); true when it had to.
bool make_inward(const CellFaces& cf, int32_t* hs, size_t n, const double* P) {
    double v6 = 0;
    for (size_t k = 0; k < n; ++k) {
        const size_t m = cf.size(hs[k] >> 1);
        const double* a = P + 3 * size_t(cf.vertex(hs[k], 0));
        for (size_t i = 1; i + 1 < m; ++i) {
            const double* b = P + 3 * size_t(cf.vertex(hs[k], i));
            const double* c = P + 3 * size_t(cf.vertex(hs[k], i + 1));
            v6 += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
        }
    }
    if (v6 <= 0) return false;
    for (size_t k = 0; k < n; ++k) hs[k] ^= 1;
    return true;
}

}  // namespace

size_t orient_cells(const IndexArray& face_offsets, const IndexArray& face_vertices, const IndexArray& cell_offsets,
                    IndexArray& cell_halffaces, const double* points) {
    const CellFaces cf{face_offsets, face_vertices};
    const size_t nc = cell_offsets.empty() ? 0 : cell_offsets.size() - 1;
    std::atomic<size_t> changed{0}, bad{nc};
    parallel_for_each(nc, [&](size_t c) {
        int32_t* hs = cell_halffaces.data() + cell_offsets[c];
        const size_t n = size_t(cell_offsets[c + 1] - cell_offsets[c]);
        if (consistent(cf, hs, n)) return;
        if (orient(cf, hs, n, points)) {
            ++changed;
        } else {
            size_t cur = bad.load();
            while (c < cur && !bad.compare_exchange_weak(cur, c)) {
            }
        }
    });
    if (bad.load() < nc)
        throw InvalidInput("cell " + std::to_string(bad.load()) + " is not closed: some edge of its faces is not shared by exactly two of them");
    // Cells left pointing out of themselves that claim a half-face another
    // cell has: turn them (repeat, as a turn can free or claim others).
    size_t nh = 0;
    for (int32_t h : cell_halffaces) nh = std::max(nh, size_t(h) + 1);
    for (bool again = true; again;) {
        again = false;
        std::vector<int32_t> owner(nh + 1, kNone);
        std::vector<uint8_t> conflicted(nc, 0);
        for (size_t c = 0; c < nc; ++c)
            for (int32_t k = cell_offsets[c]; k < cell_offsets[c + 1]; ++k) {
                int32_t& o = owner[size_t(cell_halffaces[size_t(k)])];
                if (o != kNone) conflicted[c] = conflicted[size_t(o)] = 1;
                o = int32_t(c);
            }
        for (size_t c = 0; c < nc; ++c) {
            if (!conflicted[c]) continue;
            int32_t* hs = cell_halffaces.data() + cell_offsets[c];
            if (make_inward(cf, hs, size_t(cell_offsets[c + 1] - cell_offsets[c]), points)) ++changed, again = true;
        }
    }
    return changed.load();
}

}  // namespace of::volume
