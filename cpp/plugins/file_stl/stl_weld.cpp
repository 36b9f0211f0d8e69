#include "openflipper/plugins/file_stl/stl_weld.h"

#include <cstring>

namespace of::io {

namespace {

template <class T>
uint64_t bits(T v) {
    v += T(0);  // -0 -> +0
    if constexpr (sizeof(T) == 4) {
        uint32_t u;
        std::memcpy(&u, &v, 4);
        return u;
    } else {
        uint64_t u;
        std::memcpy(&u, &v, 8);
        return u;
    }
}

template <class T>
void weld(const T* c, size_t n, std::vector<double>& points, std::vector<uint32_t>& indices) {
    size_t cap = 16;
    while (cap < 2 * n) cap <<= 1;
    const size_t mask = cap - 1;
    constexpr uint32_t kEmpty = UINT32_MAX;
    std::vector<uint32_t> table(cap, kEmpty);
    std::vector<T> unique;  // the welded points in T, for exact comparison
    unique.reserve(3 * (n / 4 + 16));
    indices.reserve(indices.size() + n);
    for (size_t i = 0; i < n; ++i) {
        const T* p = c + 3 * i;
        const uint64_t bx = bits(p[0]), by = bits(p[1]), bz = bits(p[2]);
        uint64_t h = bx * 0x9E3779B97F4A7C15ull ^ (by + 0x632BE59BD9B4E019ull) * 0xC2B2AE3D27D4EB4Full ^ bz * 0x165667B19E3779F9ull;
        h ^= h >> 29;
        size_t slot = size_t(h) & mask;
        for (;;) {
            const uint32_t k = table[slot];
            if (k == kEmpty) {
                const uint32_t id = uint32_t(unique.size() / 3);
                table[slot] = id;
                unique.insert(unique.end(), {p[0] + T(0), p[1] + T(0), p[2] + T(0)});
                indices.push_back(id);
                break;
            }
            const T* q = &unique[3 * size_t(k)];
            if (bits(q[0]) == bx && bits(q[1]) == by && bits(q[2]) == bz) {
                indices.push_back(k);
                break;
            }
            slot = (slot + 1) & mask;
        }
    }
    points.insert(points.end(), unique.begin(), unique.end());
}

}  // namespace

void weld_corners(const float* corners, size_t n, std::vector<double>& points, std::vector<uint32_t>& indices) {
    weld(corners, n, points, indices);
}
void weld_corners(const double* corners, size_t n, std::vector<double>& points, std::vector<uint32_t>& indices) {
    weld(corners, n, points, indices);
}

}  // namespace of::io
