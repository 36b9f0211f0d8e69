#pragma once
// B-spline basis functions and knot-vector checks shared by curves and
// surfaces (Piegl & Tiller, The NURBS Book, 2nd ed., chapter 2). A knot
// vector of n control points and degree p has n + p + 1 non-decreasing
// knots; the domain is [U[p], U[n]] (clamped or not).
#include <cstddef>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace of::bspline {

constexpr int kMaxDegree = 31;  // fixed-size scratch in the kernels

// Throws InvalidInput naming `what` ("knots", "knots_u") and the offending
// index when: degree < 1 or > kMaxDegree, n_control < degree + 1, the count is
// not n_control + degree + 1, a knot is not finite, knots decrease, the
// domain is empty, or a knot inside the domain repeats more than degree
// times (the curve would break apart there).
void check_knots(std::span<const double> knots, int degree, size_t n_control, const std::string& what);
// Throws InvalidInput unless every weight is finite and > 0 (naming `what` and the index).
void check_weights(std::span<const double> weights, size_t n_control, const std::string& what);
// Throws InvalidInput unless every coordinate is finite.
void check_finite(std::span<const double> values, size_t width, const std::string& what);

inline std::pair<double, double> domain(std::span<const double> knots, int degree) {
    return {knots[size_t(degree)], knots[knots.size() - size_t(degree) - 1]};
}

// Clamps t into [a, b] when it lies within 1e-12 (b - a) of the domain;
// throws InvalidInput naming `what`, t and the domain otherwise.
double checked_parameter(double t, std::pair<double, double> dom, const char* what);

// The knot span k with U[k] <= t < U[k+1] and p <= k < n (t == U[n] gives
// the last non-empty span). t must lie in the domain.
size_t find_span(const double* U, int p, size_t n, double t);

// N[0..p]: the p + 1 basis functions nonzero at t, N_{span-p} .. N_{span} (P&T A2.2).
void basis_functions(const double* U, int p, size_t span, double t, double* N);

// ders[k * (p + 1) + j]: the k-th derivative of N_{span-p+j} at t, for
// k = 0..nd (nd <= p; higher derivatives are zero and left to the caller) (P&T A2.3).
void basis_derivatives(const double* U, int p, size_t span, double t, int nd, double* ders);

// Multiplicity of the value u in the knot vector (exact comparison).
int multiplicity(std::span<const double> knots, double u);

// True when the first and the last p + 1 knots are equal (the curve starts
// and ends at its end control points).
bool is_clamped(std::span<const double> knots, int degree);

// Binomial coefficient as a double (small arguments).
double binomial(int n, int k);

// Points (3 per point) as homogeneous rows (w x, w y, w z, w), or a copy
// of the points when weights is empty.
std::vector<double> homogeneous(const std::vector<double>& points, const std::vector<double>& weights);

// v with 17 significant digits, for messages.
std::string number_text(double v);

}  // namespace of::bspline
