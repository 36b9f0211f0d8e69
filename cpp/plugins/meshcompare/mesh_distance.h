#pragma once
// Sampled point-to-surface distance and normal deviation from one mesh to
// another (the measures of OpenFlipper's MeshCompare plug-in).
#include <cstdint>
#include <vector>

#include "openflipper/core/progress.h"
#include "openflipper/plugins/algorithm_common/triangle_tree.h"

namespace of::compare {

using algo::Vec3;

// A surface ready for queries and sampling: its triangles, a tree over
// them, the cumulative triangle areas and area-weighted vertex normals
// computed from the positions (stored normals may be stale or the file's).
struct Surface {
    algo::TriangleSoup soup;
    algo::TriangleTree tree;
    std::vector<Vec3> vertex_normals;
    std::vector<double> area_cdf;        // running sum of triangle areas
    std::vector<int32_t> used_vertices;  // vertices referenced by a face
};
Surface make_surface(algo::TriangleSoup soup);

struct Directed {
    double max = 0, mean = 0, rms = 0;       // distances
    double normal_mean = 0, normal_max = 0;  // angles in degrees
    size_t count = 0;
};
// Distances from samples of `from` (each used vertex, then `samples`
// area-uniform random points, deterministic for a seed) to the surface
// `to`. The normal deviation compares the sample's interpolated vertex
// normal with the one at its closest point. Works in blocks (parallel
// inside, constant memory); reports 0..1 and throws Cancelled between them.
Directed directed_distance(const Surface& from, const Surface& to, size_t samples, uint64_t seed, Progress& progress);

}  // namespace of::compare
