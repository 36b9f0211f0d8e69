#pragma once
// BSplineSurface: a (rational) tensor-product B-spline surface with an
// n_u x n_v control net, and its kernels: evaluation at parameter pairs and
// on a grid (the grid contracts the net once per row of u, P&T A3.5 by rows),
// partial derivatives (A3.6, rational A4.4), normals from the first
// derivatives, and closest points by Newton (P&T 6.1). Batch kernels run in
// parallel (TBB) and write into the caller's buffer; parameters outside
// the domain throw InvalidInput.
#include <cstddef>
#include <span>
#include <utility>
#include <vector>

#include "openflipper/types/bspline_refine.h"

namespace of {

struct BSplineSurface {
    int degree_u = 3, degree_v = 3;
    std::vector<double> knots_u, knots_v;  // n_u + degree_u + 1, n_v + degree_v + 1
    size_t n_u = 0, n_v = 0;
    std::vector<double> points;   // net point (i, j) at 3 (i n_v + j)
    std::vector<double> weights;  // empty or n_u n_v, > 0

    size_t size() const { return n_u * n_v; }
    bool rational() const { return !weights.empty(); }
    std::pair<double, double> domain_u() const;
    std::pair<double, double> domain_v() const;
    void validate() const;  // throws InvalidInput naming what is wrong
    std::vector<double> homogeneous() const;  // (w x, w y, w z, w) per net point, or the points
    size_t dimension() const { return rational() ? 4 : 3; }

    // The surface as a spline in one direction (0: u, 1: v) whose control
    // rows are the net's homogeneous rows (u) or columns (v), and back: the
    // way knot insertion and degree elevation act on surfaces.
    bspline::KnotRows as_rows(int direction) const;
    static BSplineSurface from_rows(const BSplineSurface& like, int direction, const bspline::KnotRows& rows);
};

// out[3 i ..]: the point at (u[i], v[i]).
void evaluate(const BSplineSurface& s, std::span<const double> u, std::span<const double> v, double* out);
// out[3 (i v.size() + j) ..]: the point at (u[i], v[j]).
void evaluate_grid(const BSplineSurface& s, std::span<const double> u, std::span<const double> v, double* out);
// out[((i (order + 1) + k) (order + 1) + l) 3 ..]: d^(k+l) S / du^k dv^l at (u[i], v[i]), k, l = 0..order.
void derivatives(const BSplineSurface& s, std::span<const double> u, std::span<const double> v, int order, double* out);
// Unit normals S_u x S_v at (u[i], v[i]); where that vanishes (a collapsed
// edge, a pole) the normal of a point a tiny step inside is used.
void normals(const BSplineSurface& s, std::span<const double> u, std::span<const double> v, double* out);
// Closest points to queries (3 per point): uv[2 i], points[3 i] (either may be null).
void closest_points(const BSplineSurface& s, std::span<const double> queries, double* uv, double* points);

}  // namespace of
