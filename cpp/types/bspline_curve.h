#pragma once
// BSplineCurve: a (rational) B-spline curve in 3D, and its kernels:
// evaluation (de Boor by basis functions, P&T A3.1/A4.1), derivatives (A3.2,
// rational A4.2), closest point by Newton (P&T 6.1) and arc length. Batch
// kernels take a span of parameters, write into the caller's buffer and run
// in parallel (TBB). Parameters outside the domain throw InvalidInput (those
// within 1e-12 of its length are clamped onto it).
#include <cstddef>
#include <span>
#include <utility>
#include <vector>

namespace of {

struct BSplineCurve {
    int degree = 3;
    std::vector<double> knots;    // n + degree + 1, non-decreasing
    std::vector<double> points;   // 3 per control point
    std::vector<double> weights;  // empty (polynomial) or one > 0 per control point (NURBS)

    size_t size() const { return points.size() / 3; }  // control points
    bool rational() const { return !weights.empty(); }
    std::pair<double, double> domain() const;
    // Throws InvalidInput naming what is wrong (see bspline::check_knots).
    void validate() const;
    // Control points as (w x, w y, w z, w) rows, or the 3D points when polynomial.
    std::vector<double> homogeneous() const;
    size_t dimension() const { return rational() ? 4 : 3; }
};

// out[3 i ..]: the point at t[i]. out holds 3 t.size() doubles.
void evaluate(const BSplineCurve& c, std::span<const double> t, double* out);
// out[(i (order + 1) + k) 3 ..]: the k-th derivative at t[i], k = 0..order
// (order >= 0; above the degree the polynomial derivatives are zero).
void derivatives(const BSplineCurve& c, std::span<const double> t, int order, double* out);

// Closest points on the curve to queries (3 per point): the parameter in
// params[i] and the point in points[3 i] (either may be null). Starts
// Newton from the nearest of a dense sample of every knot span.
void closest_points(const BSplineCurve& c, std::span<const double> queries, double* params, double* points);

// Length of the curve between t0 and t1 (adaptive Gauss-Legendre per knot
// span, to a relative tolerance).
double arc_length(const BSplineCurve& c, double t0, double t1, double tolerance = 1e-12);

}  // namespace of
