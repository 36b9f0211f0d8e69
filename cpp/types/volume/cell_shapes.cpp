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

// Parity of the permutation taking a to b (same four values): true when even.
bool even_permutation(std::array<int32_t, 4> a, const std::array<int32_t, 4>& b) {
    int swaps = 0;
    for (size_t i = 0; i < 4; ++i)
        for (size_t j = i; j < 4; ++j)
            if (a[j] == b[i]) {
                if (j != i) std::swap(a[i], a[j]), ++swaps;
                break;
            }
    return swaps % 2 == 0;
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

bool tet_from_faces(std::span<const std::array<int32_t, 4>, 4> loops, std::array<int32_t, 4>& tet) {
    if (!closes(loops, 3)) return false;
    const auto missing = [&](size_t k, int32_t& out) {
        int found = 0;
        for (size_t g = 0; g < 4; ++g) {
            if (g == k) continue;
            for (size_t j = 0; j < 3; ++j) {
                const int32_t v = loops[g][j];
                if (std::find(loops[k].begin(), loops[k].begin() + 3, v) == loops[k].begin() + 3) {
                    if (found && v != out) return false;
                    out = v, found = 1;
                }
            }
        }
        return found == 1;
    };
    std::array<int32_t, 4> missed{};
    for (size_t k = 0; k < 4; ++k)
        if (!missing(k, missed[k])) return false;
    for (size_t i = 0; i < 4; ++i)
        for (size_t j = i + 1; j < 4; ++j)
            if (missed[i] == missed[j]) return false;
    // Faces k = 0..3 miss vertices 3, 1, 2, 0 of the tuple (see kTet).
    const std::array<int32_t, 4> by_missing{missed[3], missed[1], missed[2], missed[0]};
    // Face 0 seen from its cell (normal inward), then the vertex it misses, is a positive tet.
    const std::array<int32_t, 4> from_loop{loops[0][0], loops[0][1], loops[0][2], missed[0]};
    tet = even_permutation(by_missing, from_loop) ? by_missing : from_loop;
    return true;
}

bool hex_from_faces(std::span<const std::array<int32_t, 4>, 6> loops, std::array<int32_t, 8>& hex) {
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
        for (size_t r = 0; r < 4; ++r)
            if (loops[g][r] == hex[4])
                return loops[g][(r + 1) % 4] == hex[7] && loops[g][(r + 2) % 4] == hex[6] && loops[g][(r + 3) % 4] == hex[5];
        return false;
    }
    return false;
}

}  // namespace of::volume
