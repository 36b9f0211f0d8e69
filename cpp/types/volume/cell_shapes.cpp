#include "openflipper/types/volume/cell_shapes.h"

#include <algorithm>

namespace of::volume {

namespace {

constexpr CellShapeInfo kTet{CellType::Tetrahedron, "tetrahedron", 4, 4, 6, {3, 3, 3, 3, 0, 0},
                             {{{0, 1, 2, 0}, {0, 2, 3, 0}, {0, 3, 1, 0}, {1, 3, 2, 0}}}};
constexpr CellShapeInfo kHex{CellType::Hexahedron, "hexahedron", 8, 6, 12, {4, 4, 4, 4, 4, 4},
                             {{{4, 7, 6, 5}, {0, 1, 2, 3}, {0, 4, 5, 1}, {2, 6, 7, 3}, {3, 7, 4, 0}, {1, 5, 6, 2}}}};
constexpr CellShapeInfo kWedge{CellType::Wedge, "wedge", 6, 5, 9, {3, 3, 4, 4, 4, 0},
                               {{{0, 1, 2, 0}, {3, 5, 4, 0}, {0, 3, 4, 1}, {1, 4, 5, 2}, {2, 5, 3, 0}}}};
constexpr CellShapeInfo kPyramid{CellType::Pyramid, "pyramid", 5, 5, 8, {4, 3, 3, 3, 3, 0},
                                 {{{0, 1, 2, 3}, {0, 4, 1, 0}, {1, 4, 2, 0}, {2, 4, 3, 0}, {3, 4, 0, 0}}}};

// Whether every directed edge of the loops has its reverse among them:
// the faces close up into one consistently oriented surface.
template <size_t N>
bool closes(std::span<const std::array<int32_t, 4>, N> loops, int size) {
    for (size_t f = 0; f < N; ++f)
        for (int i = 0; i < size; ++i) {
            const int32_t a = loops[f][size_t(i)], b = loops[f][size_t((i + 1) % size)];
            if (a == b) return false;
            bool found = false;
            for (size_t g = 0; g < N && !found; ++g) {
                if (g == f) continue;
                for (int j = 0; j < size && !found; ++j)
                    found = loops[g][size_t(j)] == b && loops[g][size_t((j + 1) % size)] == a;
            }
            if (!found) return false;
        }
    return true;
}

}  // namespace

const CellShapeInfo* cell_shape(CellType t) {
    switch (t) {
        case CellType::Tetrahedron: return &kTet;
        case CellType::Hexahedron: return &kHex;
        case CellType::Wedge: return &kWedge;
        case CellType::Pyramid: return &kPyramid;
    }
    return nullptr;
}

const CellShapeInfo* cell_shape(uint8_t vtk_code) {
    switch (vtk_code) {
        case 10: return &kTet;
        case 12: return &kHex;
        case 13: return &kWedge;
        case 14: return &kPyramid;
        default: return nullptr;
    }
}

const CellShapeInfo& tetrahedron() { return kTet; }
const CellShapeInfo& hexahedron() { return kHex; }

namespace {

// +1 when loop (n vertices) is the cycle want, -1 when it is want reversed, 0 otherwise.
int same_cycle(const std::array<int32_t, 4>& loop, const std::array<int32_t, 4>& want, size_t n) {
    for (size_t r = 0; r < n; ++r) {
        bool fwd = true, back = true;
        for (size_t i = 0; i < n; ++i) {
            fwd &= loop[(r + i) % n] == want[i];
            back &= loop[(r + n - i) % n] == want[i];
        }
        if (fwd) return 1;
        if (back) return -1;
    }
    return 0;
}

// How the loops sit against shape s's faces of tuple t: +1 all as the
// table has them, -1 all reversed, 0 mixed; -2 when a face differs.
template <size_t N>
int vote(std::span<const std::array<int32_t, 4>, N> loops, const CellShapeInfo& s, const int32_t* t) {
    int plus = 0, minus = 0;
    for (size_t k = 0; k < N; ++k) {
        std::array<int32_t, 4> want{};
        for (size_t i = 0; i < s.face_size[k]; ++i) want[i] = t[s.faces[k][i]];
        const int m = same_cycle(loops[k], want, s.face_size[k]);
        if (m == 0) return -2;
        (m > 0 ? plus : minus)++;
    }
    return minus == 0 ? 1 : plus == 0 ? -1 : 0;
}

template <size_t N>
bool distinct_in_each(std::span<const std::array<int32_t, 4>, N> loops, size_t n) {
    for (const auto& l : loops)
        for (size_t i = 0; i < n; ++i)
            for (size_t j = i + 1; j < n; ++j)
                if (l[i] == l[j]) return false;
    return true;
}

bool contains(const std::array<int32_t, 4>& l, size_t n, int32_t v) { return std::find(l.begin(), l.begin() + std::ptrdiff_t(n), v) != l.begin() + std::ptrdiff_t(n); }

// The loop-based rebuild of a hex whose faces run consistently (any face order).
bool hex_from_loops(std::span<const std::array<int32_t, 4>, 6> loops, std::array<int32_t, 8>& hex) {
    if (!closes(loops, 4)) return false;
    // Half-face 1 is the bottom, (0 1 2 3) seen from inside.
    const auto& b = loops[1];
    hex = {b[0], b[1], b[2], b[3], -1, -1, -1, -1};
    std::array<bool, 6> used{};
    used[1] = true;
    for (size_t i = 0; i < 4; ++i) {
        const int32_t from = hex[i], to = hex[(i + 1) % 4];
        bool found = false;
        for (size_t g = 0; g < 6 && !found; ++g) {
            if (used[g]) continue;
            for (size_t j = 0; j < 4 && !found; ++j) {
                if (loops[g][j] != to || loops[g][(j + 1) % 4] != from) continue;
                // Side face (to, from, top of from, top of to).
                const int32_t top_from = loops[g][(j + 2) % 4], top_to = loops[g][(j + 3) % 4];
                int32_t& t_from = hex[4 + i];
                int32_t& t_to = hex[4 + (i + 1) % 4];
                if ((t_from != -1 && t_from != top_from) || (t_to != -1 && t_to != top_to)) return false;
                t_from = top_from, t_to = top_to;
                used[g] = found = true;
            }
        }
        if (!found) return false;
    }
    for (size_t i = 0; i < 8; ++i)
        for (size_t j = i + 1; j < 8; ++j)
            if (hex[i] == hex[j]) return false;
    // The face left over is the top, 4 7 6 5 in some rotation.
    for (size_t g = 0; g < 6; ++g) {
        if (used[g]) continue;
        return same_cycle(loops[g], {hex[4], hex[7], hex[6], hex[5]}, 4) == 1;
    }
    return false;
}

}  // namespace

// The tuple comes from the faces' vertex sets (face k misses tuple vertex
// 3, 1, 2, 0), which gives a written tuple back whatever the faces'
// orientation; faces that all run the other way round (another program's
// orientation of the same cell) give the tuple their orientation says.
bool tet_from_faces(std::span<const std::array<int32_t, 4>, 4> loops, std::array<int32_t, 4>& tet) {
    if (!distinct_in_each(loops, 3)) return false;
    std::array<int32_t, 4> all{};
    size_t n = 0;
    for (const auto& l : loops)
        for (size_t i = 0; i < 3; ++i) {
            if (std::find(all.begin(), all.begin() + std::ptrdiff_t(n), l[i]) != all.begin() + std::ptrdiff_t(n)) continue;
            if (n == 4) return false;
            all[n++] = l[i];
        }
    if (n != 4) return false;
    std::array<int32_t, 4> missed{};
    for (size_t k = 0; k < 4; ++k) {
        int found = 0;
        for (int32_t v : all)
            if (!contains(loops[k], 3, v)) missed[k] = v, ++found;
        if (found != 1) return false;
    }
    for (size_t i = 0; i < 4; ++i)
        for (size_t j = i + 1; j < 4; ++j)
            if (missed[i] == missed[j]) return false;
    const std::array<int32_t, 4> t{missed[3], missed[1], missed[2], missed[0]};
    const int v = vote(loops, tetrahedron(), t.data());
    // All reversed: face 0 seen from its cell, then the vertex it misses, is the positive tet.
    tet = v == -1 ? std::array<int32_t, 4>{loops[0][0], loops[0][1], loops[0][2], missed[0]} : t;
    return v != -2;
}

// By vertex sets as for tets when the faces come in opposite pairs (top,
// bottom, front, back, left, right: vertex 0 is on faces 1, 2 and 4, ...),
// else rebuilt from the loops of a consistently oriented cell.
bool hex_from_faces(std::span<const std::array<int32_t, 4>, 6> loops, std::array<int32_t, 8>& hex) {
    if (!distinct_in_each(loops, 4)) return false;
    static const int kOn[8][3] = {{1, 2, 4}, {1, 2, 5}, {1, 5, 3}, {1, 3, 4}, {0, 2, 4}, {0, 2, 5}, {0, 5, 3}, {0, 3, 4}};
    std::array<int32_t, 8> t{};
    bool sets = true;
    for (size_t i = 0; i < 8 && sets; ++i) {
        int found = 0;
        for (int32_t v : loops[size_t(kOn[i][0])])
            if (contains(loops[size_t(kOn[i][1])], 4, v) && contains(loops[size_t(kOn[i][2])], 4, v)) t[i] = v, ++found;
        sets = found == 1;
    }
    for (size_t i = 0; i < 8 && sets; ++i)
        for (size_t j = i + 1; j < 8; ++j) sets &= t[i] != t[j];
    const int v = sets ? vote(loops, hexahedron(), t.data()) : -2;
    if (v == 1 || v == 0) {
        hex = t;
        return true;
    }
    if (v == -1) {  // mirrored: the other way up
        hex = {t[4], t[5], t[6], t[7], t[0], t[1], t[2], t[3]};
        return true;
    }
    return hex_from_loops(loops, hex);
}

}  // namespace of::volume
