#pragma once
// Surface-lasso visibility (kernel, meshoptimizer style: spans in, the
// caller's mask updated in place, scratch allocated once per call).
//
// Semantics (both methods): a point is visible when it lies in the depth
// range and the segment from it (less eps, in object units, at its end)
// to the near plane along its viewing line hits no triangle.
//
// Method Auto rasterizes the triangles over the candidates' screen box into
// a depth buffer at half the view resolution (each buffer pixel center keeps
// the front triangle's depth plane). A point whose 2x2 surrounding buffer
// planes, extrapolated to it, are all at most eps in front of it (plus a
// slope-proportional slack for facets and curvature) is visible; one whose
// 4 planes are all more than 2 eps (plus slack) in front is hidden; the rest
// (silhouettes, depth steps, grazing surfaces, the view's border) get the
// exact Embree ray. It can differ from Rays only where sub-pixel occluders
// or holes hide from all 4 samples (~1e-4 of the points on real meshes).
// Rays only: meshes reaching the eye plane (w <= 0), small candidate sets.
#include <cstddef>
#include <cstdint>

#include "openflipper/selection/view_math.h"

namespace of::sel {

class TriangleBvh;

struct VisibilityMesh {
    const double* points = nullptr;  // 3 doubles per vertex
    size_t n_points = 0;
    const uint32_t* triangles = nullptr;  // 3 vertex indices per triangle
    size_t n_triangles = 0;
    const TriangleBvh* bvh = nullptr;  // of the same triangles
};

enum class VisibilityMethod { Auto, Rays };

// For each point with in[i] set, clears in[i] when the point is hidden
// (see above); points are points[i*stride .. +3]. Runs in parallel. Returns
// the number of points left set; *rays_cast (if given) gets the number of
// Embree rays cast.
size_t filter_visible(uint8_t* in, const double* points, size_t count, size_t stride, const Mat4& mvp, int width,
                      int height, const VisibilityMesh& mesh, double eps,
                      VisibilityMethod method = VisibilityMethod::Auto, size_t* rays_cast = nullptr);

// The surface lasso in one call: out[i] = 1 for the points inside the
// polygon (volume_lasso's candidates, count bytes written) that are visible
// (as filter_visible). For the mesh's own vertices the candidates, their
// projection and the rasterizer's share one pass over the points.
size_t surface_lasso(uint8_t* out, const double* points, size_t count, size_t stride, const Mat4& mvp, int width,
                     int height, const double* polygon, size_t polygon_count, const VisibilityMesh& mesh, double eps,
                     VisibilityMethod method = VisibilityMethod::Auto, size_t* rays_cast = nullptr);

}  // namespace of::sel
