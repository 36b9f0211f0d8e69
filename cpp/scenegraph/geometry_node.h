#pragma once
// GeometryNode: the scene-graph node of types that describe what to draw
// as plain arrays (points, lines, triangles, with optional per-point colors
// and normals; see render/array_gpu.h), such as types defined in Python.
// Triangles in the fill modes (flat, smooth, vertex_colors), lines in
// wireframe (and hidden line), points in the points mode; per-point colors
// color every primitive when given.
#include "openflipper/scenegraph/object_node.h"

namespace of {

class GeometryNode final : public ObjectNode {
public:
    using ObjectNode::ObjectNode;

protected:
    void emit_object(GeometrySink& sink, const TraversalState& st, DrawMode modes) const override;
};

}  // namespace of
