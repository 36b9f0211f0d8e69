#pragma once
// Skinning kernels: a mesh's bind-pose points deformed by joint transforms,
// with up to k joints per vertex. Linear blend skinning (LBS) blends the
// joints' matrices; dual-quaternion skinning (Kavan et al. 2008, "Geometric
// Skinning with Approximate Dual Quaternion Blending") blends their unit
// dual quaternions, which keeps the volume where LBS collapses it (the
// "candy wrapper" of a twisted or bent joint).
//
// Arrays are flat: points n * 3, joints and weights n * k (weight 0 for an
// unused slot; every joint index < n_joints), transforms row-major 4x4. The kernels run in parallel,
// throw nothing and write n * 3 doubles to out (which must not alias
// points).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace of {

// The rigid transforms that carry the bind pose to the pose: pose_j *
// inverse(bind_j) for each joint, as row-major 3x4 (12 doubles per joint).
// Both inputs are n_joints * 16 rigid transforms.
std::vector<double> skinning_matrices(const double* pose, const double* bind, size_t n_joints);

// out_v = sum_i w_vi * S_{j_vi} * (p_v, 1); skin: n_joints * 12 (skinning_matrices).
void linear_blend_skinning(const double* points, size_t n, const int32_t* joints, const double* weights, size_t k,
                           const double* skin, double* out);

// The same weights blending dual quaternions: each joint's (taken on the
// side of the vertex's first joint, so antipodal quaternions do not cancel),
// normalized, then applied as a rigid transform.
void dual_quaternion_skinning(const double* points, size_t n, const int32_t* joints, const double* weights, size_t k,
                              const double* skin, size_t n_joints, double* out);

}  // namespace of
