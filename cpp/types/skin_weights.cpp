#include "openflipper/types/skin_weights.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <string>

#include "openflipper/core/errors.h"
#include "openflipper/types/parallel_chunks.h"
#include "openflipper/types/skeleton.h"

namespace of {

namespace {

struct Bone {
    std::array<double, 3> a, b;
    int32_t joint;  // the joint it moves with
};

double segment_distance(const Bone& s, const double* p) {
    double ab[3], ap[3], len2 = 0, t = 0;
    for (int c = 0; c < 3; ++c) {
        ab[c] = s.b[c] - s.a[c];
        ap[c] = p[c] - s.a[c];
        len2 += ab[c] * ab[c];
        t += ab[c] * ap[c];
    }
    t = len2 > 0 ? std::clamp(t / len2, 0.0, 1.0) : 0.0;
    double d2 = 0;
    for (int c = 0; c < 3; ++c) d2 += (ap[c] - t * ab[c]) * (ap[c] - t * ab[c]);
    return std::sqrt(d2);
}

std::vector<Bone> bones_of(const SkeletonObject& s, const double* world) {
    auto position = [&](size_t j) { return std::array<double, 3>{world[16 * j + 3], world[16 * j + 7], world[16 * j + 11]}; };
    std::vector<Bone> bones;
    std::vector<bool> has_bone(s.n_joints(), false);
    for (size_t j = 0; j < s.n_joints(); ++j) {
        if (s.parent(j) >= 0) {
            bones.push_back({position(size_t(s.parent(j))), position(j), s.parent(j)});
            has_bone[size_t(s.parent(j))] = true;
        }
        if (s.has_end_site(j)) {
            const double* m = world + 16 * j;
            const double* e = s.end_sites_data() + 3 * j;
            std::array<double, 3> tip;
            for (int k = 0; k < 3; ++k) tip[k] = m[4 * k] * e[0] + m[4 * k + 1] * e[1] + m[4 * k + 2] * e[2] + m[4 * k + 3];
            bones.push_back({position(j), tip, int32_t(j)});
            has_bone[j] = true;
        }
    }
    for (size_t j = 0; j < s.n_joints(); ++j)
        if (!has_bone[j]) bones.push_back({position(j), position(j), int32_t(j)});
    return bones;
}

void check_weight(double w, size_t v) {
    if (!(w >= 0.0) || !std::isfinite(w))
        throw InvalidInput("skin weights: vertex " + std::to_string(v) + " has weight " + std::to_string(w) +
                           "; weights must be finite and >= 0");
}

// Sorts vertex v's k pairs heaviest first and makes the weights sum to 1.
void normalize_vertex(SkinWeights& out, size_t v) {
    const size_t k = out.influences;
    int32_t* j = &out.joints[v * k];
    double* w = &out.weights[v * k];
    double sum = 0;
    for (size_t i = 0; i < k; ++i) sum += w[i];
    if (!(sum > 0)) throw InvalidInput("skin weights: vertex " + std::to_string(v) + " has no weight (all are 0)");
    std::array<std::pair<double, int32_t>, 64> pairs;  // k <= 64 (checked by the callers)
    for (size_t i = 0; i < k; ++i) pairs[i] = {w[i] / sum, j[i]};
    std::stable_sort(pairs.begin(), pairs.begin() + std::ptrdiff_t(k), [](auto& a, auto& b) { return a.first > b.first; });
    for (size_t i = 0; i < k; ++i) {
        w[i] = pairs[i].first;
        j[i] = w[i] > 0 ? pairs[i].second : 0;
    }
}

void check_influences(size_t k) {
    if (k < 1 || k > 64) throw InvalidInput("skin weights: " + std::to_string(k) + " joints per vertex; 1 to 64 are supported");
}

}  // namespace

SkinWeights compute_skin_weights(const SkeletonObject& s, const double* world, const double* points, size_t n,
                                 size_t k, double falloff) {
    if (s.n_joints() == 0) throw InvalidInput("skin weights: the skeleton has no joints");
    if (!(falloff > 0) || !std::isfinite(falloff)) throw InvalidInput("skin weights: falloff must be > 0");
    k = std::min(k, s.n_joints());
    check_influences(k);
    const std::vector<Bone> bones = bones_of(s, world);
    BoundingBox box;
    for (const Bone& b : bones) box.extend(b.a.data()), box.extend(b.b.data());
    double extent = 0;
    for (int c = 0; c < 3; ++c) extent = std::max(extent, box.max[c] - box.min[c]);
    const double tiny = 1e-12 * std::max(extent, 1e-300);

    SkinWeights out;
    out.influences = k;
    out.joints.assign(n * k, 0);
    out.weights.assign(n * k, 0.0);
    detail::parallel_chunks(n, 1024, 4, [&](size_t, size_t b, size_t e) {
        std::vector<double> dist(s.n_joints());
        std::vector<int32_t> order(s.n_joints());
        for (size_t v = b; v < e; ++v) {
            std::fill(dist.begin(), dist.end(), INFINITY);
            for (const Bone& bone : bones) dist[size_t(bone.joint)] = std::min(dist[size_t(bone.joint)], segment_distance(bone, points + 3 * v));
            std::iota(order.begin(), order.end(), 0);
            const size_t keep = std::min(k + 1, order.size());
            std::partial_sort(order.begin(), order.begin() + std::ptrdiff_t(keep), order.end(),
                              [&](int32_t x, int32_t y) { return dist[size_t(x)] < dist[size_t(y)] || (dist[size_t(x)] == dist[size_t(y)] && x < y); });
            const double d0 = dist[size_t(order[0])], scale = std::max(falloff * d0, tiny);
            auto g = [&](int32_t j) { const double x = (dist[size_t(j)] - d0) / scale; return std::exp(-x * x); };
            const double floor = keep > k ? g(order[k]) : 0.0;
            double sum = 0;
            for (size_t i = 0; i < k; ++i) {
                out.joints[v * k + i] = order[i];
                out.weights[v * k + i] = g(order[i]) - floor;
                sum += out.weights[v * k + i];
            }
            if (!(sum > 0))  // ties with the first left out: share equally
                for (size_t i = 0; i < k; ++i) out.weights[v * k + i] = 1.0;
            normalize_vertex(out, v);
        }
    });
    return out;
}

SkinWeights weights_from_dense(const double* w, size_t n, size_t n_joints) {
    size_t k = 1;
    for (size_t v = 0; v < n; ++v) {
        size_t nonzero = 0;
        for (size_t j = 0; j < n_joints; ++j) {
            check_weight(w[v * n_joints + j], v);
            nonzero += w[v * n_joints + j] > 0;
        }
        k = std::max(k, nonzero);
    }
    check_influences(k);
    SkinWeights out;
    out.influences = k;
    out.joints.assign(n * k, 0);
    out.weights.assign(n * k, 0.0);
    for (size_t v = 0; v < n; ++v) {
        size_t i = 0;
        for (size_t j = 0; j < n_joints; ++j)
            if (w[v * n_joints + j] > 0) {
                out.joints[v * k + i] = int32_t(j);
                out.weights[v * k + i++] = w[v * n_joints + j];
            }
        normalize_vertex(out, v);
    }
    return out;
}

SkinWeights weights_from_sparse(const int64_t* joints, const double* w, size_t n, size_t k, size_t n_joints) {
    check_influences(k);
    SkinWeights out;
    out.influences = k;
    out.joints.resize(n * k);
    out.weights.resize(n * k);
    for (size_t v = 0; v < n; ++v) {
        for (size_t i = 0; i < k; ++i) {
            const int64_t j = joints[v * k + i];
            if (j < 0 || uint64_t(j) >= n_joints)
                throw InvalidInput("skin weights: vertex " + std::to_string(v) + " names joint " + std::to_string(j) +
                                   "; the skeleton has joints 0 to " + std::to_string(int64_t(n_joints) - 1));
            check_weight(w[v * k + i], v);
            out.joints[v * k + i] = int32_t(j);
            out.weights[v * k + i] = w[v * k + i];
        }
        normalize_vertex(out, v);
    }
    return out;
}

}  // namespace of
