#pragma once
// The Skeleton type's hooks for the TypeRegistry: info, the whole data as
// named arrays (what an `add` command carries), the arrays Python writes
// through views, and assigning one of them by name.
//
// Encoded arrays: "parents" int32 (J), "offsets" and "end_sites" float64
// (J, 3) (NaN rows: no end site), "channel_counts" int32 (J), "channels"
// uint8 (C) (Channel values), "animations/<name>" float64 (F, C),
// "selection.joints" bool (J) and "selection.bones" bool (B) (optional
// when decoding: nothing selected).
// Attributes: "joint_names" and "animation_names" (one per line),
// "frame_time/<name>", "pose_animation", "pose_frame". Bindings to meshes
// are relations in a scene, not data of the skeleton: they are not encoded.
#include <memory>
#include <string>
#include <vector>

#include "openflipper/core/type_registry.h"
#include "openflipper/types/skeleton.h"

namespace of {

// joints, channels, animations, frames and frame_time (of the pose's
// animation, else the first), roots, end_sites, rotation_orders ("ZYX,
// ZXY"), bound_meshes, animation and frame of the pose.
ValueDict skeleton_info(const SkeletonObject& s);

EncodedObject encode_skeleton(const SkeletonObject& s);
// Throws InvalidInput naming the array or attribute that does not fit.
std::unique_ptr<SkeletonObject> decode_skeleton(const EncodedObject& e);

// The array slot of an animation's values: "animations/<name>".
std::string animation_slot(const std::string& animation);

// "rest_offsets" (J, 3) and "animations/<name>" (F, C), both float64,
// Geometry; "selection.joints" (J) and "selection.bones" (B), bool, Selection.
std::vector<ArraySlot> skeleton_arrays(SkeletonObject& s);
// Copies a into the named slot (same shape; InvalidInput otherwise).
void assign_skeleton_array(SkeletonObject& s, const std::string& name, const NdArray& a);

}  // namespace of
