#include "openflipper/types/point_cloud_radii.h"

#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "openflipper/core/errors.h"
#include "openflipper/types/parallel_chunks.h"

namespace of {

namespace {

// nanoflann's dataset interface over a flat xyz array.
struct FlatPoints {
    const double* xyz;
    size_t n;
    size_t kdtree_get_point_count() const { return n; }
    double kdtree_get_pt(size_t i, size_t dim) const { return xyz[3 * i + dim]; }
    template <class Box>
    bool kdtree_get_bbox(Box&) const { return false; }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, FlatPoints>, FlatPoints, 3, size_t>;

}  // namespace

void estimate_point_radii(const double* xyz, size_t n, int k, float* out) {
    if (k < 1) throw InvalidInput("estimate_point_radii: k must be >= 1, got " + std::to_string(k));
    if (n < 2) throw InvalidInput("estimate_point_radii: needs at least 2 points, got " + std::to_string(n));
    const size_t kk = std::min<size_t>(size_t(k), n - 1) + 1;  // the query point finds itself first
    FlatPoints points{xyz, n};
    Tree tree(3, points, nanoflann::KDTreeSingleIndexAdaptorParams(16));  // builds the index
    detail::parallel_chunks(n, 4096, 4, [&](size_t, size_t begin, size_t end) {
        std::vector<size_t> index(kk);
        std::vector<double> dist2(kk);
        for (size_t i = begin; i < end; ++i) {
            size_t found = tree.knnSearch(xyz + 3 * i, kk, index.data(), dist2.data());
            out[i] = found ? float(std::sqrt(dist2[found - 1])) : 0.0f;  // sorted ascending: the last is the k-th
        }
    });
}

std::vector<float> estimate_point_radii(const double* xyz, size_t n, int k) {
    std::vector<float> r(n);
    estimate_point_radii(xyz, n, k, r.data());
    return r;
}

}  // namespace of
