#pragma once
// Retargeting: an animation recorded on one skeleton played on another of
// the same topology (as the OpenFlipper paper transfers captured motion
// onto the skeletons in a scene). Joints correspond by name, through a map
// from source to target names (a joint the map leaves out keeps its name).
// Each joint's local rotation is carried over (copied when both joints
// list the same rotation channels, else re-expressed in the target's
// rotation order), position channels are scaled by `scale`. This assumes
// both rest poses face the same way joint by joint (both T-poses, say);
// limb lengths may differ.
#include <map>
#include <optional>
#include <string>

#include "openflipper/types/skeleton.h"

namespace of {

struct RetargetOptions {
    std::map<std::string, std::string> joint_map;  // source name -> target name
    // Factor for translations; default: the target's summed rest bone
    // length over the source's (the ratio of the skeletons' sizes).
    std::optional<double> scale;
};

// `animation` of source as an animation of target (same frame time).
// Throws InvalidInput when the joints do not correspond one to one, a
// joint's parent does not map to its counterpart's parent, or a target
// joint's rotation channels cannot hold the source joint's rotations
// (fewer than three axes, different from the source's), naming the joints.
Animation retarget(const SkeletonObject& source, const std::string& animation, const SkeletonObject& target,
                   const RetargetOptions& options = {});

}  // namespace of
