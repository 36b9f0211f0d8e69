#pragma once
// GPU geometry of Skeleton objects (their TypeHooks::gpu), in the pose
// they show, from skeleton_shape.h. One vertex buffer holds, in this
// order, two points per segment (the lines), 24 per segment (the
// octahedra, each face with its own normal) and the unit sphere's points
// per joint; the edge buffer joins the line points, the triangle buffer
// holds the octahedra's faces and then the spheres'. Each vertex has its
// element's color: bones and tips kBoneColor, joints kJointColor, selected
// bones and joints kSelectedColor.
#include <array>
#include <cstdint>
#include <memory>

#include "openflipper/render/gpu_geometry.h"
#include "openflipper/types/skeleton.h"

namespace of {

namespace skeleton_colors {
constexpr std::array<float, 3> kBoneColor{0.80f, 0.60f, 0.20f};
constexpr std::array<float, 3> kJointColor{0.20f, 0.40f, 0.80f};
constexpr std::array<float, 3> kSelectedColor{1.00f, 0.10f, 0.10f};
}  // namespace skeleton_colors

// Where the parts lie in the triangle buffer (in indices), for the node.
struct SkeletonGpuLayout {
    uint32_t octahedra_first = 0, octahedra_count = 0;
    uint32_t spheres_first = 0, spheres_count = 0;
    static SkeletonGpuLayout of(const SkeletonObject& s);
};

std::shared_ptr<const GpuGeometryBuilder> skeleton_gpu();

}  // namespace of
