#pragma once
// The selector of BSplineCurve and BSplineSurface (their TypeHooks::selector).
//
// Primitives: "control_point" (mask selection.control_points), "knot"
// (curves, mask selection.knots) or "knot_u" / "knot_v" (surfaces, masks
// selection.knots_u / knots_v), each picked at its marker (bspline_drawing.h);
// and points on the curve or surface, kept as their parameters
// (selection.parameters, a value primitive applied by
// bspline.select_parameters) in two spaces:
//   "point"      embedding space: a sphere holds the samples within the radius (object units) of the picked point;
//   "parameter"  parameter space: a sphere holds the samples within the radius (parameter units) of the picked parameter.
// Toggle picks the parameter whose point is nearest the click's ray (a
// curve: the sample drawn nearest the click within kPickRadiusPx pixels,
// refined; a surface: the front-most sample within that radius, refined),
// the lasso keeps the samples whose points project inside. Samples: the
// drawing's tessellation parameters.
// Metaphors: toggle, sphere, volume_lasso for every primitive.
#include <memory>

#include "openflipper/selection/selector.h"

namespace of::sel {

constexpr double kBSplinePickRadiusPx = 4.0;

std::shared_ptr<const Selector> bspline_selector(bool surface);  // curves or surfaces

}  // namespace of::sel
