#pragma once
// Welds triangle-soup corners with exactly equal coordinates (as STL
// readers need): an open-addressing hash table over the coordinates, in
// one pass, keeping first-seen order.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace of::io {

// corners: 3 values per corner, n corners. Appends the distinct points to
// `points` and one index per corner to `indices`.
void weld_corners(const float* corners, size_t n, std::vector<double>& points, std::vector<uint32_t>& indices);
void weld_corners(const double* corners, size_t n, std::vector<double>& points, std::vector<uint32_t>& indices);

}  // namespace of::io
