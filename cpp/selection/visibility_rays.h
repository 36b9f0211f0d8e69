#pragma once
// Part of the surface lasso's visibility (visibility.cpp): exact Embree
// rays for the points the depth buffer cannot decide, cast from the near
// plane to each point (less eps) in packets of 16, sorted by 8x8-pixel tiles.
#include <cstddef>
#include <cstdint>

#include "openflipper/selection/view_math.h"

namespace of::sel {

class TriangleBvh;

// For the points with in[i] == want: in[i] becomes 1 (visible) or 0.
// Returns the number of rays cast. Runs in parallel.
size_t cast_rays(uint8_t* in, uint8_t want, const double* points, size_t count, size_t stride, const Mat4& mvp,
                 int width, int height, const TriangleBvh& bvh, double eps);

}  // namespace of::sel
