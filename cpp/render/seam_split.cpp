#include "openflipper/render/seam_split.h"

#include <bit>
#include <unordered_map>

namespace of {

SeamSplit split_seams(std::vector<uint32_t>& corners, const std::vector<float>& corner_uv, size_t n_vertices) {
    SeamSplit s;
    s.uv.assign(2 * n_vertices, 0.0f);
    std::vector<uint8_t> seen(n_vertices, 0);
    // (vertex, u, v) of each copy made so far, as one hashable key.
    struct Key {
        uint32_t v, u, w;
        bool operator==(const Key&) const = default;
    };
    struct Hash {
        size_t operator()(const Key& k) const { return (size_t(k.v) * 0x9E3779B97F4A7C15ull) ^ (size_t(k.u) << 21) ^ k.w; }
    };
    std::unordered_map<Key, uint32_t, Hash> copies;
    for (size_t i = 0; i < corners.size(); ++i) {
        const uint32_t v = corners[i];
        const float u = corner_uv[2 * i], w = corner_uv[2 * i + 1];
        if (!seen[v]) {
            seen[v] = 1;
            s.uv[2 * size_t(v)] = u;
            s.uv[2 * size_t(v) + 1] = w;
            continue;
        }
        if (s.uv[2 * size_t(v)] == u && s.uv[2 * size_t(v) + 1] == w) continue;
        const Key key{v, std::bit_cast<uint32_t>(u), std::bit_cast<uint32_t>(w)};
        auto [it, added] = copies.emplace(key, uint32_t(n_vertices + s.source.size()));
        if (added) {
            s.source.push_back(v);
            s.uv.insert(s.uv.end(), {u, w});
        }
        corners[i] = it->second;
    }
    return s;
}

}  // namespace of
