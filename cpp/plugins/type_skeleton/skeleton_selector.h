#pragma once
// The selector of Skeleton objects (their TypeHooks::selector), on what
// skeleton_shape.h draws. Primitives: "joint" (mask joint_selection),
// "subtree" (the same mask: what a metaphor chooses as for "joint", with
// every descendant of each chosen joint added) and "bone" (a joint and its
// parent; mask bone_selection, bone b ends at joint bone_joints()[b]).
// Tips to end sites are not bones. The mode applies to each index chosen
// (a subtree toggled flips each of its joints).
//
// Metaphors (every primitive):
//   toggle        joint: the nearest sphere the click's ray hits, else the
//                 joint whose center projects within kSkeletonPickRadiusPx
//                 of the click (nearest, then front-most); bone: the bone
//                 whose projected segment passes nearest the click, within
//                 kSkeletonPickRadiusPx (front-most on ties)
//   volume_lasso  joints whose centers, bones whose midpoints project
//                 inside the polygon
//   sphere        joints (centers) and bones (midpoints) within the radius
//                 of the point picked under the click
#include <memory>

#include "openflipper/selection/selector.h"

namespace of {

constexpr double kSkeletonPickRadiusPx = 4.0;

std::shared_ptr<const sel::Selector> skeleton_selector();

}  // namespace of
