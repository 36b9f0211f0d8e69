#pragma once
// PointCloudNode: the scene-graph node of PointCloud objects: round points,
// in their colors when the cloud has them, in every draw mode it supports,
// lit by their normals (two-sided), or shaded as small spheres without them.
#include "openflipper/scenegraph/object_node.h"

namespace of {

class PointCloudNode final : public ObjectNode {
public:
    using ObjectNode::ObjectNode;

protected:
    void emit_object(GeometrySink& sink, const TraversalState& st, DrawMode modes) const override;
};

}  // namespace of
