#include "openflipper/types/bspline_curve.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "openflipper/core/errors.h"
#include "openflipper/types/bspline_basis.h"

namespace of {

using bspline::kMaxDegree;

std::pair<double, double> BSplineCurve::domain() const { return bspline::domain(knots, degree); }

void BSplineCurve::validate() const {
    if (points.size() % 3) throw InvalidInput("control_points must hold 3 coordinates per point");
    bspline::check_knots(knots, degree, size(), "knots");
    bspline::check_finite(points, 3, "control_points");
    if (rational()) bspline::check_weights(weights, size(), "weights");
}

std::vector<double> BSplineCurve::homogeneous() const { return bspline::homogeneous(points, weights); }

namespace {

constexpr size_t kGrain = 2048;  // parameters per parallel task

// The curve's data for the kernels: knots, homogeneous rows, degree.
// cppcheck does not follow the member uses inside the kernel templates.
struct Kernel {
    // cppcheck-suppress unusedStructMember
    const double* U;
    // cppcheck-suppress unusedStructMember
    const double* P;  // dim doubles per control point
    // cppcheck-suppress unusedStructMember
    int p;
    // cppcheck-suppress unusedStructMember
    size_t n;
    std::pair<double, double> dom;
};

template <int D>
void point_at(const Kernel& k, double t, double* out) {
    size_t span = bspline::find_span(k.U, k.p, k.n, t);
    double N[kMaxDegree + 1];
    bspline::basis_functions(k.U, k.p, span, t, N);
    const double* row = k.P + (span - size_t(k.p)) * D;
    double acc[D] = {};
    for (int j = 0; j <= k.p; ++j)
        for (int d = 0; d < D; ++d) acc[d] += N[j] * row[size_t(j) * D + size_t(d)];
    if constexpr (D == 4) {
        double inv = 1.0 / acc[3];
        for (int d = 0; d < 3; ++d) out[d] = acc[d] * inv;
    } else {
        for (int d = 0; d < 3; ++d) out[d] = acc[d];
    }
}

// out[k * 3 ..] for k = 0..order: derivatives of the (rational) curve at t.
template <int D>
void derivs_at(const Kernel& k, double t, int order, double* out) {
    const int p = k.p, nd = std::min(order, p);
    size_t span = bspline::find_span(k.U, p, k.n, t);
    double ders[(kMaxDegree + 1) * (kMaxDegree + 1)];
    bspline::basis_derivatives(k.U, p, span, t, nd, ders);
    const double* row = k.P + (span - size_t(p)) * D;
    // A[j]: j-th derivative of the homogeneous curve (zero above nd).
    double A[kMaxDegree + 2][D] = {};
    for (int j = 0; j <= nd; ++j)
        for (int i = 0; i <= p; ++i)
            for (int d = 0; d < D; ++d) A[j][d] += ders[j * (p + 1) + i] * row[size_t(i) * D + size_t(d)];
    if constexpr (D == 3) {
        for (int j = 0; j <= order; ++j)
            for (int d = 0; d < 3; ++d) out[j * 3 + d] = j <= nd ? A[j][d] : 0.0;
    } else {
        // P&T A4.2: C^(j) = (A^(j) - sum_i binom(j, i) w^(i) C^(j-i)) / w.
        for (int j = 0; j <= order; ++j) {
            for (int d = 0; d < 3; ++d) {
                double v = j <= nd ? A[j][d] : 0.0;
                for (int i = 1; i <= std::min(j, nd); ++i) v -= bspline::binomial(j, i) * A[i][3] * out[(j - i) * 3 + d];
                out[j * 3 + d] = v / A[0][3];
            }
        }
    }
}

// A2.2 with the knot differences' reciprocals of one span precomputed:
// inv[j (j - 1) / 2 + r] = 1 / (U[span + r + 1] - U[span + 1 - j + r]).
template <int P>
inline void span_reciprocals(const double* U, size_t span, double* inv) {
    for (int j = 1; j <= P; ++j)
        for (int r = 0; r < j; ++r) inv[j * (j - 1) / 2 + r] = 1.0 / (U[span + size_t(r) + 1] - U[span + 1 - size_t(j) + size_t(r)]);
}

template <int P>
inline void basis_with(const double* U, size_t span, double t, const double* inv, double* N) {
    double left[P + 1], right[P + 1];
    N[0] = 1.0;
    for (int j = 1; j <= P; ++j) {
        left[j] = t - U[span + 1 - size_t(j)];
        right[j] = U[span + size_t(j)] - t;
        double saved = 0.0;
        for (int r = 0; r < j; ++r) {
            double temp = N[r] * inv[j * (j - 1) / 2 + r];
            N[r] = saved + right[r + 1] * temp;
            saved = left[j - r] * temp;
        }
        N[j] = saved;
    }
}

// Points at t[lo..hi); sorted parameters reuse the previous span and its reciprocals.
template <int D, int P>
void points_fixed(const Kernel& k, const double* t, size_t lo, size_t hi, double* out) {
    const double* U = k.U;
    size_t span = bspline::find_span(U, P, k.n, t[lo]);
    double N[P + 1], inv[P * (P + 1) / 2];
    span_reciprocals<P>(U, span, inv);
    for (size_t i = lo; i < hi; ++i) {
        const double x = t[i];
        if (!(x >= U[span] && x < U[span + 1])) {
            size_t next = bspline::find_span(U, P, k.n, x);
            if (next != span) span = next, span_reciprocals<P>(U, span, inv);
        }
        basis_with<P>(U, span, x, inv, N);
        const double* row = k.P + (span - size_t(P)) * D;
        double acc[D] = {};
        for (int j = 0; j <= P; ++j)
            for (int d = 0; d < D; ++d) acc[d] += N[j] * row[size_t(j) * D + size_t(d)];
        double* o = out + 3 * i;
        if constexpr (D == 4) {
            const double w = 1.0 / acc[3];
            o[0] = acc[0] * w, o[1] = acc[1] * w, o[2] = acc[2] * w;
        } else {
            o[0] = acc[0], o[1] = acc[1], o[2] = acc[2];
        }
    }
}

template <int D>
void points_range(const Kernel& k, const double* t, size_t lo, size_t hi, double* out) {
    switch (k.p) {
        case 1: return points_fixed<D, 1>(k, t, lo, hi, out);
        case 2: return points_fixed<D, 2>(k, t, lo, hi, out);
        case 3: return points_fixed<D, 3>(k, t, lo, hi, out);
        case 4: return points_fixed<D, 4>(k, t, lo, hi, out);
        case 5: return points_fixed<D, 5>(k, t, lo, hi, out);
        default:
            for (size_t i = lo; i < hi; ++i) point_at<D>(k, t[i], out + 3 * i);
    }
}

template <class F>
void for_parameters(size_t m, F&& f, size_t grain = kGrain) {
    if (m < grain) {
        f(size_t(0), m);
        return;
    }
    tbb::parallel_for(tbb::blocked_range<size_t>(0, m, grain), [&](const tbb::blocked_range<size_t>& r) { f(r.begin(), r.end()); });
}

// Checks every parameter first, so a bad one throws before any work; the
// parameters themselves unless some need clamping onto the domain (then a
// clamped copy in `storage`).
std::span<const double> checked(std::span<const double> t, std::pair<double, double> dom, std::vector<double>& storage) {
    bool inside = true;
    for (double x : t) inside &= x >= dom.first && x <= dom.second;
    if (inside) return t;
    storage.assign(t.begin(), t.end());
    for (double& x : storage) x = bspline::checked_parameter(x, dom, "parameter");
    return storage;
}

struct Prepared {
    std::vector<double> pw;
    Kernel k;
    explicit Prepared(const BSplineCurve& c) : pw(c.homogeneous()) {
        c.validate();
        k = {c.knots.data(), pw.data(), c.degree, c.size(), c.domain()};
    }
};

void derivs_any(const Kernel& k, bool rational, double t, int order, double* out) {
    if (rational) derivs_at<4>(k, t, order, out);
    else derivs_at<3>(k, t, order, out);
}

double dot(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// 8-point Gauss-Legendre on [a, b] of the curve's speed.
double gauss_length(const Kernel& k, bool rational, double a, double b) {
    static constexpr double x[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
    static constexpr double w[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
    double mid = 0.5 * (a + b), half = 0.5 * (b - a), sum = 0;
    double d[6];
    for (int i = 0; i < 4; ++i)
        for (double s : {-1.0, 1.0}) {
            derivs_any(k, rational, mid + s * half * x[i], 1, d);
            sum += w[i] * std::sqrt(dot(d + 3, d + 3));
        }
    return sum * half;
}

double adaptive_length(const Kernel& k, bool rational, double a, double b, double whole, double tol, int depth) {
    double m = 0.5 * (a + b);
    double left = gauss_length(k, rational, a, m), right = gauss_length(k, rational, m, b);
    if (depth >= 40 || std::fabs(left + right - whole) <= tol * std::max(std::fabs(left + right), 1e-300)) return left + right;
    return adaptive_length(k, rational, a, m, left, tol, depth + 1) + adaptive_length(k, rational, m, b, right, tol, depth + 1);
}

}  // namespace

void evaluate(const BSplineCurve& c, std::span<const double> t, double* out) {
    Prepared prep(c);
    std::vector<double> storage;
    std::span<const double> ts = checked(t, prep.k.dom, storage);
    const bool rational = c.rational();
    for_parameters(ts.size(), [&](size_t lo, size_t hi) {
        if (rational) points_range<4>(prep.k, ts.data(), lo, hi, out);
        else points_range<3>(prep.k, ts.data(), lo, hi, out);
    }, 16384);
}

void derivatives(const BSplineCurve& c, std::span<const double> t, int order, double* out) {
    if (order < 0 || order > kMaxDegree) throw InvalidInput("derivative order must be in 0.." + std::to_string(kMaxDegree));
    Prepared prep(c);
    std::vector<double> storage;
    std::span<const double> ts = checked(t, prep.k.dom, storage);
    const bool rational = c.rational();
    const size_t stride = size_t(order + 1) * 3;
    for_parameters(ts.size(), [&](size_t lo, size_t hi) {
        for (size_t i = lo; i < hi; ++i) derivs_any(prep.k, rational, ts[i], order, out + i * stride);
    });
}

void closest_points(const BSplineCurve& c, std::span<const double> queries, double* params, double* points) {
    Prepared prep(c);
    const Kernel& k = prep.k;
    const bool rational = c.rational();
    const double a = k.dom.first, b = k.dom.second;  // not a structured binding: clang 14 cannot capture one
    // Start values: samples spread over every non-empty span.
    std::vector<double> st, sp;
    const int per_span = std::max(8, 4 * (c.degree + 1));
    for (size_t s = size_t(c.degree); s < c.size(); ++s) {
        double u0 = c.knots[s], u1 = c.knots[s + 1];
        if (u1 <= u0) continue;
        for (int i = 0; i < per_span; ++i) st.push_back(u0 + (u1 - u0) * i / per_span);
    }
    st.push_back(b);
    sp.resize(st.size() * 3);
    for (size_t i = 0; i < st.size(); ++i) {
        if (rational) point_at<4>(k, st[i], &sp[3 * i]);
        else point_at<3>(k, st[i], &sp[3 * i]);
    }
    const size_t m = queries.size() / 3;
    for_parameters(m, [&](size_t lo, size_t hi) {
        for (size_t q = lo; q < hi; ++q) {
            const double* P = &queries[3 * q];
            size_t best = 0;
            double best_d = std::numeric_limits<double>::infinity();
            for (size_t i = 0; i < st.size(); ++i) {
                double dx = sp[3 * i] - P[0], dy = sp[3 * i + 1] - P[1], dz = sp[3 * i + 2] - P[2];
                double d = dx * dx + dy * dy + dz * dz;
                if (d < best_d) best_d = d, best = i;
            }
            double t = st[best];
            double d[9], r[3];
            for (int it = 0; it < 50; ++it) {
                derivs_any(k, rational, t, 2, d);
                for (int j = 0; j < 3; ++j) r[j] = d[j] - P[j];
                double f = dot(d + 3, r), fp = dot(d + 6, r) + dot(d + 3, d + 3);
                if (!(fp > 0)) fp = dot(d + 3, d + 3);
                if (!(fp > 0)) break;  // a stationary point of the curve
                double next = std::clamp(t - f / fp, a, b);
                bool done = std::fabs(next - t) <= 1e-15 * (b - a);
                t = next;
                if (done) break;
            }
            double pt[3];
            if (rational) point_at<4>(k, t, pt);
            else point_at<3>(k, t, pt);
            double dn = (pt[0] - P[0]) * (pt[0] - P[0]) + (pt[1] - P[1]) * (pt[1] - P[1]) + (pt[2] - P[2]) * (pt[2] - P[2]);
            if (best_d < dn) {  // Newton left the basin: keep the sample
                t = st[best];
                std::copy(&sp[3 * best], &sp[3 * best] + 3, pt);
            }
            if (params) params[q] = t;
            if (points) std::copy(pt, pt + 3, points + 3 * q);
        }
    }, 32);
}

double arc_length(const BSplineCurve& c, double t0, double t1, double tolerance) {
    Prepared prep(c);
    t0 = bspline::checked_parameter(t0, prep.k.dom, "t0");
    t1 = bspline::checked_parameter(t1, prep.k.dom, "t1");
    double sign = 1;
    if (t1 < t0) std::swap(t0, t1), sign = -1;
    double total = 0;
    for (size_t s = size_t(c.degree); s < c.size(); ++s) {
        double u0 = std::max(c.knots[s], t0), u1 = std::min(c.knots[s + 1], t1);
        if (u1 <= u0) continue;  // the speed is smooth inside a span
        total += adaptive_length(prep.k, c.rational(), u0, u1, gauss_length(prep.k, c.rational(), u0, u1), tolerance, 0);
    }
    return sign * total;
}

}  // namespace of
