#pragma once
// The triangle order a mesh is drawn in, in two steps of meshoptimizer,
// each with the source triangle of each output triangle (so per-triangle
// data, such as the face of each drawn triangle, follows the new order):
// cache_order, the vertex-cache order (meshopt_optimizeVertexCacheFifo: on
// igea after one Loop step about 4x faster than meshopt_optimizeVertexCache,
// ACMR 0.64 against 0.68 after both steps), then overdraw_order of that.
// Pure functions of their inputs, so they run on any thread: the GPU cache
// draws the first frames in the cache order and runs the overdraw step in
// the background; the swap gives the image the synchronous path gives.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace of {

struct IndexOrder {
    std::vector<uint32_t> triangles;  // 3 per triangle, the optimized order
    std::vector<uint32_t> source;     // output triangle -> input triangle
    double acmr = 0;                  // of `triangles` (32-entry FIFO)
};

// tris: 3 indices per triangle into nv vertices.
IndexOrder cache_order(const std::vector<uint32_t>& tris, size_t nv);
// tris in cache order; positions: 3 floats per vertex (overdraw's view directions).
IndexOrder overdraw_order(const std::vector<uint32_t>& tris, const std::vector<float>& positions, size_t nv);
// Both steps, with one source recovery (the synchronous path).
IndexOrder full_order(const std::vector<uint32_t>& tris, const std::vector<float>& positions, size_t nv);

}  // namespace of
