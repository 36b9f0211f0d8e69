#pragma once
// Splat radii of a point cloud estimated from its k nearest neighbours:
// each point's radius is the distance to its k-th nearest other point
// (a k-d tree from nanoflann; O(n log n), in parallel on TBB). On a regular
// grid of spacing h, k = 8 gives h * sqrt(2): discs that cover the grid.
#include <cstddef>
#include <vector>

namespace of {

// xyz: n points, 3 doubles each. Writes n radii into out (n floats, caller-owned).
// k is clamped to n - 1. Throws InvalidInput for k < 1 or fewer than 2 points.
void estimate_point_radii(const double* xyz, size_t n, int k, float* out);
std::vector<float> estimate_point_radii(const double* xyz, size_t n, int k);

}  // namespace of
