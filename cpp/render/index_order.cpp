#include "openflipper/render/index_order.h"

#include <meshoptimizer.h>

#include <algorithm>

namespace of {

namespace {

// out[t] = the input triangle whose corners out's triangle t has, in the
// same cyclic order (meshoptimizer moves triangles whole; a rotation is
// accepted all the same). Input triangles are bucketed by their smallest
// corner (a counting sort), each used once, so duplicates map one to one.
std::vector<uint32_t> source_triangles(const std::vector<uint32_t>& in, const std::vector<uint32_t>& out, size_t nv) {
    const size_t n = in.size() / 3;
    auto lowest = [](const uint32_t* t) { return std::min({t[0], t[1], t[2]}); };
    std::vector<uint32_t> start(nv + 1, 0), bucket(n);
    for (size_t t = 0; t < n; ++t) ++start[lowest(&in[3 * t]) + 1];
    for (size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
    std::vector<uint32_t> fill(start.begin(), start.end() - 1);
    for (size_t t = 0; t < n; ++t) bucket[fill[lowest(&in[3 * t])]++] = uint32_t(t);
    std::vector<uint8_t> used(n, 0);
    std::vector<uint32_t> source(n, 0);
    auto same_cycle = [](const uint32_t* a, const uint32_t* b) {
        for (int r = 0; r < 3; ++r)
            if (a[0] == b[r] && a[1] == b[(r + 1) % 3] && a[2] == b[(r + 2) % 3]) return true;
        return false;
    };
    for (size_t t = 0; t < n; ++t) {
        const uint32_t* o = &out[3 * t];
        const uint32_t v = lowest(o);
        for (uint32_t i = start[v]; i < start[v + 1]; ++i) {
            const uint32_t s = bucket[i];
            if (!used[s] && same_cycle(o, &in[3 * s])) {
                used[s] = 1;
                source[t] = s;
                break;
            }
        }
    }
    return source;
}

// r.triangles's sources in tris and its cache-miss ratio.
void describe_order(const std::vector<uint32_t>& tris, IndexOrder& r, size_t nv) {
    r.source = source_triangles(tris, r.triangles, nv);
    r.acmr = tris.empty() ? 0 : meshopt_analyzeVertexCache(r.triangles.data(), r.triangles.size(), nv, 32, 0, 0).acmr;
}

}  // namespace

IndexOrder cache_order(const std::vector<uint32_t>& tris, size_t nv) {
    IndexOrder r;
    r.triangles.resize(tris.size());
    if (!tris.empty()) meshopt_optimizeVertexCacheFifo(r.triangles.data(), tris.data(), tris.size(), nv, 16);
    describe_order(tris, r, nv);
    return r;
}

IndexOrder overdraw_order(const std::vector<uint32_t>& tris, const std::vector<float>& positions, size_t nv) {
    IndexOrder r;
    r.triangles.resize(tris.size());
    if (!tris.empty()) meshopt_optimizeOverdraw(r.triangles.data(), tris.data(), tris.size(), positions.data(), nv, 12, 1.05f);
    describe_order(tris, r, nv);
    return r;
}

IndexOrder full_order(const std::vector<uint32_t>& tris, const std::vector<float>& positions, size_t nv) {
    IndexOrder r;
    r.triangles.resize(tris.size());
    if (!tris.empty()) {
        std::vector<uint32_t> cached(tris.size());
        meshopt_optimizeVertexCacheFifo(cached.data(), tris.data(), tris.size(), nv, 16);
        meshopt_optimizeOverdraw(r.triangles.data(), cached.data(), cached.size(), positions.data(), nv, 12, 1.05f);
    }
    describe_order(tris, r, nv);
    return r;
}

}  // namespace of
