#pragma once
// Least-squares approximation of points by a B-spline curve of a given
// degree and number of control points (Piegl & Tiller 9.4.1): chord-length
// parameters, knots by averaging (P&T eq. 9.69), the end points
// interpolated, the rest solving the normal equations.
#include <span>

#include "openflipper/types/bspline_curve.h"

namespace of {

// points: 3 per point, at least count of them; 1 <= degree < count.
// Throws InvalidInput naming the argument (too few points, coincident
// consecutive points only, ...).
BSplineCurve fit_curve(std::span<const double> points, int degree, int count);

}  // namespace of
