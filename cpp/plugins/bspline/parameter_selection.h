#pragma once
// bspline.select_parameters: applies a selection of points on a curve or
// surface, given by their parameters, to selection.parameters: "select"
// adds those not yet there, "deselect" removes equal ones, "toggle" does
// either per value. What scene.select(obj, metaphor, "point" | "parameter")
// records (the B-spline selector's value primitive).
#include "openflipper/core/function_registry.h"

namespace of::bspline_ops {

Value select_parameters(FunctionCall& c);

}  // namespace of::bspline_ops
