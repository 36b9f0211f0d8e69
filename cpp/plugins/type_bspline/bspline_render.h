#pragma once
// The rendering hooks of BSplineCurve and BSplineSurface: GPU geometry
// (bspline_gpu.cpp) and the scene-graph node (bspline_node.cpp).
//
// Draw modes: "wireframe" (a curve's tessellated polyline, a surface's
// tessellation edges), "smooth" / "flat" (a surface's tessellation, normals
// from the derivatives), "control_net" (control polygon / net),
// "control_points" and "knots" (markers; selected ones in the selection
// color). Points picked on the curve or surface (selection.parameters)
// show in every mode.
#include <memory>

#include "openflipper/render/gpu_geometry.h"
#include "openflipper/scenegraph/object_node.h"

namespace of {

std::shared_ptr<const GpuGeometryBuilder> bspline_gpu();

class BSplineNode final : public ObjectNode {
public:
    using ObjectNode::ObjectNode;

protected:
    void emit_object(GeometrySink& sink, const TraversalState& st, DrawMode modes) const override;
};

}  // namespace of
