#include "openflipper/types/bspline_basis.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "openflipper/core/errors.h"

namespace of::bspline {

namespace {

std::string num(double v) { return number_text(v); }

}  // namespace

std::string number_text(double v) {
    std::ostringstream s;
    s.precision(17);
    s << v;
    return s.str();
}

std::vector<double> homogeneous(const std::vector<double>& points, const std::vector<double>& weights) {
    if (weights.empty()) return points;
    std::vector<double> pw(weights.size() * 4);
    for (size_t i = 0; i < weights.size(); ++i) {
        for (size_t d = 0; d < 3; ++d) pw[i * 4 + d] = points[i * 3 + d] * weights[i];
        pw[i * 4 + 3] = weights[i];
    }
    return pw;
}

void check_knots(std::span<const double> U, int p, size_t n, const std::string& what) {
    if (p < 1) throw InvalidInput("degree must be at least 1, got " + std::to_string(p));
    if (p > kMaxDegree) throw InvalidInput("degree " + std::to_string(p) + " is above the supported " + std::to_string(kMaxDegree));
    if (n < size_t(p) + 1)
        throw InvalidInput("degree " + std::to_string(p) + " needs at least " + std::to_string(p + 1) +
                           " control points, got " + std::to_string(n) + (what == "knots" ? "" : " (" + what + ")"));
    if (U.size() != n + size_t(p) + 1)
        throw InvalidInput(what + ": " + std::to_string(n) + " control points of degree " + std::to_string(p) + " need n + p + 1 = " +
                           std::to_string(n + size_t(p) + 1) + " knots, got " + std::to_string(U.size()));
    for (size_t i = 0; i < U.size(); ++i) {
        if (!std::isfinite(U[i])) throw InvalidInput(what + "[" + std::to_string(i) + "] is not finite (" + num(U[i]) + ")");
        if (i && U[i] < U[i - 1])
            throw InvalidInput(what + " must be non-decreasing: " + what + "[" + std::to_string(i) + "] = " + num(U[i]) + " < " +
                               what + "[" + std::to_string(i - 1) + "] = " + num(U[i - 1]));
    }
    auto [a, b] = domain(U, p);
    if (!(a < b)) throw InvalidInput(what + ": the domain [" + num(a) + ", " + num(b) + "] (knots p and n) is empty");
    for (size_t i = 0; i < U.size();) {
        size_t j = i;
        while (j < U.size() && U[j] == U[i]) ++j;
        size_t mult = j - i;
        bool inside = U[i] > a && U[i] < b;
        if ((inside && mult > size_t(p)) || mult > size_t(p) + 1)
            throw InvalidInput(what + ": the knot " + num(U[i]) + " (index " + std::to_string(i) + ") repeats " + std::to_string(mult) +
                               " times; at most " + std::to_string(inside ? p : p + 1) + (inside ? " inside the domain" : ""));
        i = j;
    }
}

void check_weights(std::span<const double> w, size_t n, const std::string& what) {
    if (w.size() != n)
        throw InvalidInput(what + ": one weight per control point needed (" + std::to_string(n) + "), got " + std::to_string(w.size()));
    for (size_t i = 0; i < w.size(); ++i)
        if (!(std::isfinite(w[i]) && w[i] > 0))
            throw InvalidInput(what + "[" + std::to_string(i) + "] = " + num(w[i]) + ": weights must be finite and positive");
}

void check_finite(std::span<const double> v, size_t width, const std::string& what) {
    for (size_t i = 0; i < v.size(); ++i)
        if (!std::isfinite(v[i]))
            throw InvalidInput(what + "[" + std::to_string(i / width) + "] is not finite (" + num(v[i]) + ")");
}

double checked_parameter(double t, std::pair<double, double> dom, const char* what) {
    auto [a, b] = dom;
    double slack = 1e-12 * (b - a);
    if (t >= a && t <= b) return t;
    if (t >= a - slack && t < a) return a;
    if (t <= b + slack && t > b) return b;
    throw InvalidInput(std::string(what) + " " + num(t) + " is outside the domain [" + num(a) + ", " + num(b) + "]");
}

size_t find_span(const double* U, int p, size_t n, double t) {
    if (t >= U[n]) {  // the end of the domain belongs to the last non-empty span
        size_t k = n - 1;
        while (k > size_t(p) && U[k] == U[n]) --k;
        return k;
    }
    if (t <= U[p]) {
        size_t k = size_t(p);
        while (U[k + 1] <= t) ++k;
        return k;
    }
    // Largest k in [p, n-1] with U[k] <= t.
    const double* it = std::upper_bound(U + p, U + n, t);
    return size_t(it - U) - 1;
}

void basis_functions(const double* U, int p, size_t span, double t, double* N) {
    double left[kMaxDegree + 1], right[kMaxDegree + 1];
    N[0] = 1.0;
    for (int j = 1; j <= p; ++j) {
        left[j] = t - U[span + 1 - size_t(j)];
        right[j] = U[span + size_t(j)] - t;
        double saved = 0.0;
        for (int r = 0; r < j; ++r) {
            double temp = N[r] / (right[r + 1] + left[j - r]);
            N[r] = saved + right[r + 1] * temp;
            saved = left[j - r] * temp;
        }
        N[j] = saved;
    }
}

void basis_derivatives(const double* U, int p, size_t span, double t, int nd, double* ders) {
    const int w = p + 1;
    double ndu[kMaxDegree + 1][kMaxDegree + 1];
    double a[2][kMaxDegree + 1];
    double left[kMaxDegree + 1], right[kMaxDegree + 1];
    ndu[0][0] = 1.0;
    for (int j = 1; j <= p; ++j) {
        left[j] = t - U[span + 1 - size_t(j)];
        right[j] = U[span + size_t(j)] - t;
        double saved = 0.0;
        for (int r = 0; r < j; ++r) {
            ndu[j][r] = right[r + 1] + left[j - r];  // lower triangle: knot differences
            double temp = ndu[r][j - 1] / ndu[j][r];
            ndu[r][j] = saved + right[r + 1] * temp;  // upper triangle: basis functions
            saved = left[j - r] * temp;
        }
        ndu[j][j] = saved;
    }
    for (int j = 0; j <= p; ++j) ders[j] = ndu[j][p];
    for (int r = 0; r <= p; ++r) {
        int s1 = 0, s2 = 1;
        a[0][0] = 1.0;
        for (int k = 1; k <= nd; ++k) {
            double d = 0.0;
            int rk = r - k, pk = p - k;
            if (r >= k) {
                a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
                d = a[s2][0] * ndu[rk][pk];
            }
            int j1 = rk >= -1 ? 1 : -rk;
            int j2 = (r - 1 <= pk) ? k - 1 : p - r;
            for (int j = j1; j <= j2; ++j) {
                a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
                d += a[s2][j] * ndu[rk + j][pk];
            }
            if (r <= pk) {
                a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
                d += a[s2][k] * ndu[r][pk];
            }
            ders[k * w + r] = d;
            std::swap(s1, s2);
        }
    }
    double f = p;
    for (int k = 1; k <= nd; ++k) {
        for (int j = 0; j <= p; ++j) ders[k * w + j] *= f;
        f *= p - k;
    }
}

int multiplicity(std::span<const double> knots, double u) {
    return int(std::count(knots.begin(), knots.end(), u));
}

bool is_clamped(std::span<const double> U, int p) {
    for (size_t i = 1; i <= size_t(p); ++i)
        if (U[i] != U[0] || U[U.size() - 1 - i] != U.back()) return false;
    return true;
}

double binomial(int n, int k) {
    if (k < 0 || k > n) return 0.0;
    double r = 1.0;
    for (int i = 1; i <= k; ++i) r = r * double(n - k + i) / double(i);
    return std::round(r);
}

}  // namespace of::bspline
