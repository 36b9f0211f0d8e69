#pragma once
// Welds triangle-soup corners with exactly equal coordinates (as STL
// readers need), keeping first-seen order; -0 and +0 are the same
// coordinate, NaNs equal when their bits are. Runs in parallel (hash
// partitions, see stl_weld.cpp) with the same result as a serial pass.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "openflipper/types/mesh_arrays.h"

namespace of::io {

// corners: 3 values per corner, n corners. Appends the distinct points to
// `points` and one index per corner to `indices`. Returns whether a facet
// (corners 3k, 3k + 1, 3k + 2 of these n) uses one point twice.
bool weld_corners(const double* corners, size_t n, PointBuffer& points, IndexBuffer& indices);
// The corners of n binary STL facets (50 bytes each: normal, 3 corners of
// 3 little-endian floats, attribute), read in place; the same result.
bool weld_binary_facets(const char* facets, size_t n, PointBuffer& points, IndexBuffer& indices);

}  // namespace of::io
