#include "openflipper/plugins/file_stl/stl_weld.h"

#include <cstring>

#include "openflipper/plugins/file_common/binary_reader.h"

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
uint64_t hash(const T* p) {
    uint64_t h = bits(p[0]) * 0x9E3779B97F4A7C15ull ^ (bits(p[1]) + 0x632BE59BD9B4E019ull) * 0xC2B2AE3D27D4EB4Full ^
                 bits(p[2]) * 0x165667B19E3779F9ull;
    return h ^ (h >> 29);
}

// corner(i, xyz) writes corner i's coordinates. The table starts at about
// one slot per two corners (closed meshes have ~6 corners per vertex) and
// doubles when half full.
template <class T, class Corner>
void weld(size_t n, Corner corner, PointBuffer& points, std::vector<uint32_t>& indices) {
    constexpr uint32_t kEmpty = UINT32_MAX;
    size_t cap = 1024;
    while (cap < n / 2) cap <<= 1;
    std::vector<uint32_t> table(cap, kEmpty);
    std::vector<T> unique;  // the welded points in T, for exact comparison
    unique.reserve(3 * (n / 4 + 16));
    indices.reserve(indices.size() + n);
    auto find = [&](const T* p, size_t mask) {
        size_t slot = size_t(hash(p)) & mask;
        for (;;) {
            const uint32_t k = table[slot];
            if (k == kEmpty) return slot;
            const T* q = &unique[3 * size_t(k)];
            if (bits(q[0]) == bits(p[0]) && bits(q[1]) == bits(p[1]) && bits(q[2]) == bits(p[2])) return slot;
            slot = (slot + 1) & mask;
        }
    };
    size_t count = 0;
    T p[3];
    for (size_t i = 0; i < n; ++i) {
        corner(i, p);
        const size_t slot = find(p, cap - 1);
        if (table[slot] != kEmpty) {
            indices.push_back(table[slot]);
            continue;
        }
        table[slot] = uint32_t(count);
        indices.push_back(uint32_t(count++));
        unique.insert(unique.end(), {p[0] + T(0), p[1] + T(0), p[2] + T(0)});
        if (2 * count > cap) {  // rehash into twice the slots
            cap <<= 1;
            table.assign(cap, kEmpty);
            for (uint32_t k = 0; k < count; ++k) table[find(&unique[3 * size_t(k)], cap - 1)] = k;
        }
    }
    points.insert(points.end(), unique.begin(), unique.end());
}

}  // namespace

void weld_corners(const double* corners, size_t n, PointBuffer& points, std::vector<uint32_t>& indices) {
    weld<double>(n, [&](size_t i, double* p) { std::memcpy(p, corners + 3 * i, 3 * sizeof(double)); }, points, indices);
}

void weld_binary_facets(const char* facets, size_t n, PointBuffer& points, std::vector<uint32_t>& indices) {
    weld<float>(
        3 * n,
        [&](size_t i, float* p) {
            const char* c = facets + 50 * (i / 3) + 12 + 12 * (i % 3);
            for (int k = 0; k < 3; ++k) p[k] = load_value<float>(c + 4 * k, false);
        },
        points, indices);
}

}  // namespace of::io
