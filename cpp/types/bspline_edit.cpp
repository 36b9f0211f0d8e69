#include "openflipper/types/bspline_edit.h"

#include "openflipper/core/errors.h"
#include "openflipper/types/bspline_basis.h"

namespace of {

bspline::KnotRows as_rows(const BSplineCurve& c) {
    c.validate();
    bspline::KnotRows r;
    r.degree = c.degree;
    r.knots = c.knots;
    r.width = c.dimension();
    r.rows = c.homogeneous();
    return r;
}

BSplineCurve curve_from_rows(const bspline::KnotRows& r) {
    BSplineCurve c;
    c.degree = r.degree;
    c.knots = r.knots;
    if (r.width == 3) {
        c.points = r.rows;
        return c;
    }
    const size_t n = r.size();
    c.points.resize(n * 3);
    c.weights.resize(n);
    for (size_t i = 0; i < n; ++i) {
        double w = r.rows[i * 4 + 3];
        c.weights[i] = w;
        for (size_t d = 0; d < 3; ++d) c.points[i * 3 + d] = r.rows[i * 4 + d] / w;
    }
    return c;
}

BSplineCurve insert_knot(const BSplineCurve& c, double u, int times) { return curve_from_rows(bspline::insert_knot(as_rows(c), u, times)); }

BSplineCurve refine(const BSplineCurve& c, std::span<const double> knots) { return curve_from_rows(bspline::refine(as_rows(c), knots)); }

BSplineCurve elevate_degree(const BSplineCurve& c, int times) { return curve_from_rows(bspline::elevate_degree(as_rows(c), times)); }

std::vector<double> uniform_refinement(std::span<const double> U, int p, int segments) {
    if (segments < 1) throw InvalidInput("refine: segments must be at least 1, got " + std::to_string(segments));
    std::vector<double> out;
    const size_t n = U.size() - size_t(p) - 1;
    for (size_t k = size_t(p); k < n; ++k)
        if (U[k + 1] > U[k])
            for (int i = 1; i < segments; ++i) out.push_back(U[k] + (U[k + 1] - U[k]) * i / segments);
    return out;
}

namespace {

void check_direction(int direction) {
    if (direction != 0 && direction != 1) throw InvalidInput("direction must be 0 (u) or 1 (v), got " + std::to_string(direction));
}

template <class F>
BSplineSurface in_direction(const BSplineSurface& s, int direction, F&& f) {
    check_direction(direction);
    s.validate();
    BSplineSurface out = BSplineSurface::from_rows(s, direction, f(s.as_rows(direction)));
    out.validate();
    return out;
}

}  // namespace

BSplineSurface insert_knot(const BSplineSurface& s, int direction, double t, int times) {
    return in_direction(s, direction, [&](const bspline::KnotRows& r) { return bspline::insert_knot(r, t, times); });
}

BSplineSurface refine(const BSplineSurface& s, int direction, std::span<const double> knots) {
    return in_direction(s, direction, [&](const bspline::KnotRows& r) { return bspline::refine(r, knots); });
}

BSplineSurface elevate_degree(const BSplineSurface& s, int direction, int times) {
    return in_direction(s, direction, [&](const bspline::KnotRows& r) { return bspline::elevate_degree(r, times); });
}

}  // namespace of
