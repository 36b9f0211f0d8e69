#pragma once
// Shape-preserving edits of curves and surfaces (knot insertion,
// refinement, degree elevation) by way of the row algorithms of
// bspline_refine.h on homogeneous control points. Surfaces take a
// direction: 0 for u, 1 for v. Each returns the new geometry and leaves
// its argument alone; bad arguments throw InvalidInput.
#include <span>

#include "openflipper/types/bspline_curve.h"
#include "openflipper/types/bspline_refine.h"
#include "openflipper/types/bspline_surface.h"

namespace of {

bspline::KnotRows as_rows(const BSplineCurve& c);
BSplineCurve curve_from_rows(const bspline::KnotRows& r);  // width 3 (polynomial) or 4 (homogeneous)

BSplineCurve insert_knot(const BSplineCurve& c, double u, int times = 1);
BSplineCurve refine(const BSplineCurve& c, std::span<const double> knots);
BSplineCurve elevate_degree(const BSplineCurve& c, int times = 1);
// Knots that split every non-empty span into `segments` equal parts.
std::vector<double> uniform_refinement(std::span<const double> knots, int degree, int segments);

BSplineSurface insert_knot(const BSplineSurface& s, int direction, double t, int times = 1);
BSplineSurface refine(const BSplineSurface& s, int direction, std::span<const double> knots);
BSplineSurface elevate_degree(const BSplineSurface& s, int direction, int times = 1);

}  // namespace of
