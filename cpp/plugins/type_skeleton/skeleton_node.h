#pragma once
// SkeletonNode: the scene-graph node of Skeleton objects. Draw modes
// (the type's own, listed by the type_skeleton plug-in): "bone_octahedra"
// (lit octahedral bones), "joint_spheres" (lit spheres at the joints) and
// "bone_lines" (unlit lines), each in its elements' colors (skeleton_gpu.h).
#include "openflipper/scenegraph/object_node.h"

namespace of {

// The bits of the skeleton's draw modes (registered on first use; the plug-in registers them at load).
DrawMode bone_lines_mode();
DrawMode bone_octahedra_mode();
DrawMode joint_spheres_mode();

class SkeletonNode final : public ObjectNode {
public:
    using ObjectNode::ObjectNode;

protected:
    void emit_object(GeometrySink& sink, const TraversalState& st, DrawMode modes) const override;
};

}  // namespace of
