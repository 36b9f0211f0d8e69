#pragma once
// How a skeleton looks, shared by its GPU geometry and its selector, so
// what is picked is what is drawn. In the pose the skeleton shows:
//   - a bone of the skeleton (parent -> joint) and a tip (joint -> its End
//     Site) are each a segment; tips are drawn but are not bones to select;
//   - joints are spheres of one radius, kJointRadius times the diagonal of
//     the rest pose's box (joints and end sites; 1 when that is 0), so the
//     spheres keep their size while the skeleton moves;
//   - an octahedral bone has its apex at the parent, its tip at the joint
//     and a square ring, kRingAt of the way along, whose corners lie
//     kRingWidth times the bone's length off its axis.
#include <array>
#include <cstdint>
#include <vector>

#include "openflipper/types/skeleton.h"

namespace of::skeleton_shape {

constexpr double kJointRadius = 0.015;
constexpr double kRingAt = 0.2;
constexpr double kRingWidth = 0.1;
// The sphere's tessellation: rings of latitude x meridians (the drawn
// silhouette is within 1 - cos(pi / kSphereSlices) = 2% of the radius).
constexpr int kSphereStacks = 8, kSphereSlices = 16;

using Vec3 = std::array<double, 3>;

struct Segment {
    Vec3 a, b;
    int64_t bone = -1;  // the bone it draws, -1 for a tip
};

struct Shape {
    std::vector<Vec3> joints;       // world positions in the current pose (object space)
    std::vector<Segment> segments;  // the bones in bone order, then the tips in joint order
    double joint_radius = 1;
};

// The skeleton's shape in the pose it shows.
Shape shape_of(const SkeletonObject& s);
// The number of segments shape_of gives (bones and tips), without posing.
size_t n_segments(const SkeletonObject& s);

// The six corners of an octahedral bone from a to b: a, the four ring
// corners (in order around the axis), b. A zero-length bone collapses to a.
std::array<Vec3, 6> octahedron(const Vec3& a, const Vec3& b);
// The eight faces of octahedron() as corner indices, outward facing.
const std::array<std::array<int, 3>, 8>& octahedron_faces();

// A unit sphere: (kSphereStacks + 1) * (kSphereSlices + 1) points (also
// their normals) and its triangles as point indices.
const std::vector<Vec3>& unit_sphere_points();
const std::vector<std::array<uint32_t, 3>>& unit_sphere_triangles();

}  // namespace of::skeleton_shape
