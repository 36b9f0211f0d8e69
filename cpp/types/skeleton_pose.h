#pragma once
// Forward kinematics of a Skeleton (see skeleton.h for the conventions):
// world transforms of every joint as row-major 4x4 matrices, n_joints * 16
// doubles per pose, for one motion row, for every frame of an animation at
// once (in parallel), and for a fractional frame, interpolated between its
// two neighbours (translations linearly, rotations by slerp on the shortest
// arc), which plays an animation back at another rate.
#include <cstddef>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "openflipper/types/skeleton.h"

namespace of {

// A joint's transform relative to its parent.
struct LocalTransform {
    glm::dquat rotation{1, 0, 0, 0};
    glm::dvec3 translation{0, 0, 0};
};

// Local transforms of every joint for one motion row (n_channels values;
// nullptr: the rest pose). out: n_joints entries.
void local_transforms(const SkeletonObject& s, const double* row, LocalTransform* out);
// World transforms (n_joints * 16) from local ones.
void world_transforms(const SkeletonObject& s, const LocalTransform* locals, double* out);

// World transforms for one motion row (nullptr: the rest pose); out: n_joints * 16.
void pose_row(const SkeletonObject& s, const double* row, double* out);
// Every frame of `a` (a's rows are s's channels); out: n_frames * n_joints * 16.
void pose_all_frames(const SkeletonObject& s, const Animation& a, double* out);
// Frame `frame` of `a`, clamped into [0, n_frames - 1]; a whole frame gives
// exactly pose_row of its row. out: n_joints * 16.
void pose_at_frame(const SkeletonObject& s, const Animation& a, double frame, double* out);
// The pose the skeleton shows (SkeletonObject::pose()).
std::vector<double> current_transforms(const SkeletonObject& s);

// The rotation of `channels` (degrees, in that order) for a joint whose
// rotation channels are `order` (e.g. Z, X, Y), as a quaternion.
glm::dquat euler_to_quat(const Channel* order, const double* degrees, size_t n);
// Inverse of euler_to_quat for three distinct rotation axes: angles in
// degrees, the middle one in [-90, 90].
void quat_to_euler(const glm::dquat& q, const Channel* order, double* degrees);

}  // namespace of
