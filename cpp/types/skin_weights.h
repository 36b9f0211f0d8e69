#pragma once
// Skin weights: which joints move a vertex, and how much. Stored as k
// (joint, weight) pairs per vertex, heaviest first, weights >= 0 summing
// to 1 (unused slots: joint 0, weight 0).
//
// Computed weights (compute_skin_weights) follow the bones: a bone is the
// segment from a joint to a child (or to its end site), and moves with
// that joint; a joint without either has a bone of length 0 at its place.
// For a vertex at distance d_j from joint j's nearest bone and d_0 from the
// nearest bone of all, the influence of j is
//     g_j = exp(-((d_j - d_0) / (falloff * d_0))^2),
// so a vertex near one bone follows it alone and one halfway between two
// bones follows both equally, over a blend zone that scales with the
// distance from the bones (a limb's thickness). The k joints with the
// largest g are kept with weights g_j - g_(k+1) (the first left out), so
// weights change continuously where the k-th and (k+1)-th joints swap,
// then normalized.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace of {

class SkeletonObject;

struct SkinWeights {
    size_t influences = 0;        // k
    std::vector<int32_t> joints;  // n * k
    std::vector<double> weights;  // n * k
    size_t n_vertices() const { return influences ? joints.size() / influences : 0; }
};

// Weights for points (n * 3) from the bones of s posed by `world`
// (n_joints * 16, e.g. current_transforms). k is capped at the joint
// count; falloff > 0. Runs in parallel.
SkinWeights compute_skin_weights(const SkeletonObject& s, const double* world, const double* points, size_t n,
                                 size_t k, double falloff);

// Weights from a dense (n, n_joints) array: the nonzero entries of each
// row (k = the most in any row), normalized. Throws InvalidInput for a
// negative or non-finite weight or a row without weight, naming the vertex.
SkinWeights weights_from_dense(const double* w, size_t n, size_t n_joints);
// Weights from (n, k) joint indices and (n, k) weights, normalized and
// sorted heaviest first. Throws InvalidInput as above, and for a joint
// index outside [0, n_joints).
SkinWeights weights_from_sparse(const int64_t* joints, const double* w, size_t n, size_t k, size_t n_joints);

}  // namespace of
