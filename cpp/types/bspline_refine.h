#pragma once
// Shape-preserving changes of a B-spline's representation: knot insertion
// (Boehm; P&T A5.1), refinement (many knots), degree elevation (P&T A5.9)
// and clamping of an unclamped knot vector. They work on KnotRows, a
// B-spline whose control points are rows of any width: a curve's
// homogeneous points (width 3 or 4) or a surface's whole rows or columns of
// its net (width n_v * 4), so one implementation serves curves and both
// directions of surfaces.
#include <cstddef>
#include <span>
#include <vector>

namespace of::bspline {

struct KnotRows {
    int degree = 0;
    std::vector<double> knots;  // size() + degree + 1
    size_t width = 0;           // doubles per control row
    std::vector<double> rows;   // size() * width

    size_t size() const { return width ? rows.size() / width : 0; }
};

// Inserts u `times` times (Boehm). u must lie in the domain and end with a
// multiplicity of at most degree (InvalidInput otherwise, naming it).
KnotRows insert_knot(const KnotRows& c, double u, int times);
// Inserts every value of `knots` (sorted or not; repeats insert repeatedly).
KnotRows refine(const KnotRows& c, std::span<const double> knots);
// Makes the first and last degree + 1 knots equal to the domain's ends by
// inserting them (the spline on its domain is unchanged) and drops the
// control rows and knots outside the domain.
KnotRows clamp(const KnotRows& c);
// Raises the degree by `times` (>= 1); unclamped knot vectors are clamped first.
KnotRows elevate_degree(const KnotRows& c, int times);

}  // namespace of::bspline
