#include "openflipper/types/bspline_surface.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "openflipper/core/errors.h"
#include "openflipper/types/bspline_basis.h"

namespace of {

using bspline::kMaxDegree;

std::pair<double, double> BSplineSurface::domain_u() const { return bspline::domain(knots_u, degree_u); }
std::pair<double, double> BSplineSurface::domain_v() const { return bspline::domain(knots_v, degree_v); }

void BSplineSurface::validate() const {
    if (points.size() != size() * 3)
        throw InvalidInput("control_points: a " + std::to_string(n_u) + " x " + std::to_string(n_v) + " net needs " +
                           std::to_string(size() * 3) + " coordinates, got " + std::to_string(points.size()));
    bspline::check_knots(knots_u, degree_u, n_u, "knots_u");
    bspline::check_knots(knots_v, degree_v, n_v, "knots_v");
    bspline::check_finite(points, 3, "control_points");
    if (rational()) bspline::check_weights(weights, size(), "weights");
}

std::vector<double> BSplineSurface::homogeneous() const { return bspline::homogeneous(points, weights); }

bspline::KnotRows BSplineSurface::as_rows(int direction) const {
    const size_t D = dimension();
    std::vector<double> pw = homogeneous();
    bspline::KnotRows r;
    if (direction == 0) {
        r.degree = degree_u;
        r.knots = knots_u;
        r.width = n_v * D;
        r.rows = std::move(pw);
        return r;
    }
    r.degree = degree_v;
    r.knots = knots_v;
    r.width = n_u * D;
    r.rows.resize(pw.size());
    for (size_t i = 0; i < n_u; ++i)
        for (size_t j = 0; j < n_v; ++j) std::copy_n(&pw[(i * n_v + j) * D], D, &r.rows[(j * n_u + i) * D]);
    return r;
}

BSplineSurface BSplineSurface::from_rows(const BSplineSurface& like, int direction, const bspline::KnotRows& r) {
    const size_t D = like.dimension();
    BSplineSurface s;
    s.degree_u = like.degree_u, s.degree_v = like.degree_v;
    s.knots_u = like.knots_u, s.knots_v = like.knots_v;
    std::vector<double> pw;
    if (direction == 0) {
        s.degree_u = r.degree, s.knots_u = r.knots;
        s.n_u = r.size(), s.n_v = like.n_v;
        pw = r.rows;
    } else {
        s.degree_v = r.degree, s.knots_v = r.knots;
        s.n_u = like.n_u, s.n_v = r.size();
        pw.resize(r.rows.size());
        for (size_t j = 0; j < s.n_v; ++j)
            for (size_t i = 0; i < s.n_u; ++i) std::copy_n(&r.rows[(j * s.n_u + i) * D], D, &pw[(i * s.n_v + j) * D]);
    }
    if (D == 3) {
        s.points = std::move(pw);
        return s;
    }
    s.points.resize(s.size() * 3);
    s.weights.resize(s.size());
    for (size_t i = 0; i < s.size(); ++i) {
        double w = pw[i * 4 + 3];
        s.weights[i] = w;
        for (int d = 0; d < 3; ++d) s.points[i * 3 + size_t(d)] = pw[i * 4 + size_t(d)] / w;
    }
    return s;
}

namespace {

struct Kernel {
    std::vector<double> pw;
    const BSplineSurface* s;
    std::pair<double, double> du, dv;
    size_t D;
    explicit Kernel(const BSplineSurface& surf) : s(&surf) {
        surf.validate();
        pw = surf.homogeneous();
        du = surf.domain_u(), dv = surf.domain_v();
        D = surf.dimension();
    }
    const double* P(size_t i, size_t j) const { return &pw[(i * s->n_v + j) * D]; }
};

template <class F>
void parallel(size_t m, size_t grain, F&& f) {
    if (m < grain) {
        f(size_t(0), m);
        return;
    }
    tbb::parallel_for(tbb::blocked_range<size_t>(0, m, grain), [&](const tbb::blocked_range<size_t>& r) { f(r.begin(), r.end()); });
}

std::vector<double> checked(std::span<const double> t, std::pair<double, double> dom, const char* what) {
    std::vector<double> out(t.begin(), t.end());
    for (double& x : out) x = bspline::checked_parameter(x, dom, what);
    return out;
}

// Spans and basis functions of parameters in one direction, (p + 1) per parameter.
struct Basis {
    std::vector<size_t> span;
    std::vector<double> N;
    Basis(const std::vector<double>& U, int p, size_t n, const std::vector<double>& t) : span(t.size()), N(t.size() * size_t(p + 1)) {
        parallel(t.size(), 4096, [&](size_t lo, size_t hi) {
            for (size_t i = lo; i < hi; ++i) {
                span[i] = bspline::find_span(U.data(), p, n, t[i]);
                bspline::basis_functions(U.data(), p, span[i], t[i], &N[i * size_t(p + 1)]);
            }
        });
    }
};

template <size_t D>
void finish_point(const double* acc, double* out) {
    if constexpr (D == 4) {
        double inv = 1.0 / acc[3];
        for (int d = 0; d < 3; ++d) out[d] = acc[d] * inv;
    } else {
        for (int d = 0; d < 3; ++d) out[d] = acc[d];
    }
}

// One row of the grid: the v basis (compile-time degree Q) against the
// net contracted with the row's u basis.
template <size_t D, int Q>
void grid_row(const double* temp, const Basis& bv, size_t nv, double* o) {
    for (size_t j = 0; j < nv; ++j) {
        const double* Nv = &bv.N[j * size_t(Q + 1)];
        const double* t = temp + (bv.span[j] - size_t(Q)) * D;
        double acc[D] = {};
        for (int s = 0; s <= Q; ++s)
            for (size_t d = 0; d < D; ++d) acc[d] += Nv[s] * t[size_t(s) * D + d];
        finish_point<D>(acc, o + j * 3);
    }
}

template <size_t D>
void grid_row_any(const double* temp, const Basis& bv, int q, size_t nv, double* o) {
    switch (q) {
        case 1: return grid_row<D, 1>(temp, bv, nv, o);
        case 2: return grid_row<D, 2>(temp, bv, nv, o);
        case 3: return grid_row<D, 3>(temp, bv, nv, o);
        case 4: return grid_row<D, 4>(temp, bv, nv, o);
        case 5: return grid_row<D, 5>(temp, bv, nv, o);
        default: break;
    }
    for (size_t j = 0; j < nv; ++j) {
        const double* Nv = &bv.N[j * size_t(q + 1)];
        const double* t = temp + (bv.span[j] - size_t(q)) * D;
        double acc[D] = {};
        for (int s = 0; s <= q; ++s)
            for (size_t d = 0; d < D; ++d) acc[d] += Nv[s] * t[size_t(s) * D + d];
        finish_point<D>(acc, o + j * 3);
    }
}

template <size_t D>
void grid_rows(const Kernel& k, const Basis& bu, const Basis& bv, size_t nu, size_t nv, double* out) {
    const int p = k.s->degree_u, q = k.s->degree_v;
    const size_t cols = k.s->n_v;
    parallel(nu, 4, [&](size_t lo, size_t hi) {
        std::vector<double> temp(cols * D);
        for (size_t i = lo; i < hi; ++i) {
            // The net contracted with the u basis: one curve of n_v points for this u.
            const double* Nu = &bu.N[i * size_t(p + 1)];
            const size_t r0 = bu.span[i] - size_t(p);
            std::fill(temp.begin(), temp.end(), 0.0);
            for (int r = 0; r <= p; ++r) {
                const double* row = k.P(r0 + size_t(r), 0);
                const double a = Nu[r];
                for (size_t c = 0; c < cols * D; ++c) temp[c] += a * row[c];
            }
            grid_row_any<D>(temp.data(), bv, q, nv, out + i * nv * 3);
        }
    });
}

// SKL[(k (order + 1) + l) 3 ..] at (u, v); scratch holds 4 (order + 1)^2 + 2 (kMaxDegree + 1)^2 doubles.
void derivs_at(const Kernel& k, double u, double v, int order, double* SKL, std::vector<double>& scratch) {
    const BSplineSurface& s = *k.s;
    const int p = s.degree_u, q = s.degree_v, o1 = order + 1;
    const int du = std::min(order, p), dv = std::min(order, q);
    const size_t su = bspline::find_span(s.knots_u.data(), p, s.n_u, u);
    const size_t sv = bspline::find_span(s.knots_v.data(), q, s.n_v, v);
    const size_t D = k.D;
    scratch.resize(size_t(o1 * o1) * 4 + 2 * size_t((kMaxDegree + 1) * (kMaxDegree + 1)) + size_t(q + 1) * 4);
    double* A = scratch.data();
    double* Nu = A + o1 * o1 * 4;
    double* Nv = Nu + (kMaxDegree + 1) * (kMaxDegree + 1);
    double* temp = Nv + (kMaxDegree + 1) * (kMaxDegree + 1);
    bspline::basis_derivatives(s.knots_u.data(), p, su, u, du, Nu);
    bspline::basis_derivatives(s.knots_v.data(), q, sv, v, dv, Nv);
    std::fill(A, A + o1 * o1 * 4, 0.0);
    for (int kk = 0; kk <= du; ++kk) {
        std::fill(temp, temp + (q + 1) * 4, 0.0);
        for (int sI = 0; sI <= q; ++sI)
            for (int r = 0; r <= p; ++r) {
                const double* P = k.P(su - size_t(p) + size_t(r), sv - size_t(q) + size_t(sI));
                for (size_t d = 0; d < D; ++d) temp[sI * 4 + int(d)] += Nu[kk * (p + 1) + r] * P[d];
            }
        for (int l = 0; l <= dv; ++l)
            for (int sI = 0; sI <= q; ++sI)
                for (size_t d = 0; d < D; ++d) A[(kk * o1 + l) * 4 + int(d)] += Nv[l * (q + 1) + sI] * temp[sI * 4 + int(d)];
    }
    if (D == 3) {
        for (int i = 0; i < o1 * o1; ++i)
            for (int d = 0; d < 3; ++d) SKL[i * 3 + d] = A[i * 4 + d];
        return;
    }
    auto w = [&](int i, int j) { return A[(i * o1 + j) * 4 + 3]; };
    for (int kk = 0; kk <= order; ++kk)
        for (int l = 0; l <= order; ++l)
            for (int d = 0; d < 3; ++d) {
                double val = A[(kk * o1 + l) * 4 + d];
                for (int j = 1; j <= l; ++j) val -= bspline::binomial(l, j) * w(0, j) * SKL[(kk * o1 + l - j) * 3 + d];
                for (int i = 1; i <= kk; ++i) {
                    val -= bspline::binomial(kk, i) * w(i, 0) * SKL[((kk - i) * o1 + l) * 3 + d];
                    double v2 = 0;
                    for (int j = 1; j <= l; ++j) v2 += bspline::binomial(l, j) * w(i, j) * SKL[((kk - i) * o1 + l - j) * 3 + d];
                    val -= bspline::binomial(kk, i) * v2;
                }
                SKL[(kk * o1 + l) * 3 + d] = val / w(0, 0);
            }
}

void cross(const double* a, const double* b, double* c) {
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}
double dot(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

void normal_at(const Kernel& k, double u, double v, double* n, std::vector<double>& scratch) {
    double d[12];
    for (int attempt = 0; attempt < 4; ++attempt) {
        derivs_at(k, u, v, 1, d, scratch);
        cross(d + 6, d + 3, n);  // S_u x S_v: d holds S, S_v, S_u, S_uv
        double len = std::sqrt(dot(n, n));
        if (len > 0 && len > 1e-10 * std::sqrt(dot(d + 6, d + 6) * dot(d + 3, d + 3))) {
            for (int i = 0; i < 3; ++i) n[i] /= len;
            return;
        }
        // Step towards the middle of the domain, off a collapsed edge.
        double step = std::pow(10.0, -8 + 2 * attempt);
        u += step * ((k.du.first + k.du.second) / 2 - u >= 0 ? 1 : -1) * (k.du.second - k.du.first);
        v += step * ((k.dv.first + k.dv.second) / 2 - v >= 0 ? 1 : -1) * (k.dv.second - k.dv.first);
    }
    n[0] = n[1] = 0, n[2] = 1;
}

}  // namespace

void evaluate(const BSplineSurface& s, std::span<const double> u, std::span<const double> v, double* out) {
    if (u.size() != v.size()) throw InvalidInput("evaluate: u and v must have the same length");
    Kernel k(s);
    auto us = checked(u, k.du, "u"), vs = checked(v, k.dv, "v");
    parallel(us.size(), 1024, [&](size_t lo, size_t hi) {
        std::vector<double> scratch;
        double d[4 * 3];
        for (size_t i = lo; i < hi; ++i) {
            derivs_at(k, us[i], vs[i], 0, d, scratch);
            std::copy_n(d, 3, out + 3 * i);
        }
    });
}

void evaluate_grid(const BSplineSurface& s, std::span<const double> u, std::span<const double> v, double* out) {
    Kernel k(s);
    auto us = checked(u, k.du, "u"), vs = checked(v, k.dv, "v");
    Basis bu(s.knots_u, s.degree_u, s.n_u, us), bv(s.knots_v, s.degree_v, s.n_v, vs);
    if (k.D == 4) grid_rows<4>(k, bu, bv, us.size(), vs.size(), out);
    else grid_rows<3>(k, bu, bv, us.size(), vs.size(), out);
}

void derivatives(const BSplineSurface& s, std::span<const double> u, std::span<const double> v, int order, double* out) {
    if (u.size() != v.size()) throw InvalidInput("derivatives: u and v must have the same length");
    if (order < 0 || order > kMaxDegree) throw InvalidInput("derivative order must be in 0.." + std::to_string(kMaxDegree));
    Kernel k(s);
    auto us = checked(u, k.du, "u"), vs = checked(v, k.dv, "v");
    const size_t stride = size_t((order + 1) * (order + 1)) * 3;
    parallel(us.size(), 512, [&](size_t lo, size_t hi) {
        std::vector<double> scratch;
        for (size_t i = lo; i < hi; ++i) derivs_at(k, us[i], vs[i], order, out + i * stride, scratch);
    });
}

void normals(const BSplineSurface& s, std::span<const double> u, std::span<const double> v, double* out) {
    if (u.size() != v.size()) throw InvalidInput("normals: u and v must have the same length");
    Kernel k(s);
    auto us = checked(u, k.du, "u"), vs = checked(v, k.dv, "v");
    parallel(us.size(), 1024, [&](size_t lo, size_t hi) {
        std::vector<double> scratch;
        for (size_t i = lo; i < hi; ++i) normal_at(k, us[i], vs[i], out + 3 * i, scratch);
    });
}

void closest_points(const BSplineSurface& s, std::span<const double> queries, double* uv, double* points) {
    Kernel k(s);
    auto samples = [](const std::vector<double>& U, int p, size_t n) {
        std::vector<double> t;
        const int per = std::max(4, 2 * (p + 1));
        for (size_t i = size_t(p); i < n; ++i)
            if (U[i + 1] > U[i])
                for (int j = 0; j < per; ++j) t.push_back(U[i] + (U[i + 1] - U[i]) * j / per);
        t.push_back(U[n]);
        return t;
    };
    std::vector<double> su = samples(s.knots_u, s.degree_u, s.n_u), sv = samples(s.knots_v, s.degree_v, s.n_v);
    std::vector<double> grid(su.size() * sv.size() * 3);
    evaluate_grid(s, su, sv, grid.data());
    const size_t m = queries.size() / 3;
    parallel(m, 16, [&](size_t lo, size_t hi) {
        std::vector<double> scratch;
        double d[4 * 3 * 3];  // order 2: S_kl for k, l <= 2
        for (size_t q = lo; q < hi; ++q) {
            const double* P = &queries[3 * q];
            size_t best = 0;
            double best_d = std::numeric_limits<double>::infinity();
            for (size_t i = 0; i < su.size() * sv.size(); ++i) {
                const double* g = &grid[3 * i];
                double dd = (g[0] - P[0]) * (g[0] - P[0]) + (g[1] - P[1]) * (g[1] - P[1]) + (g[2] - P[2]) * (g[2] - P[2]);
                if (dd < best_d) best_d = dd, best = i;
            }
            double u = su[best / sv.size()], v = sv[best % sv.size()];
            for (int it = 0; it < 50; ++it) {
                derivs_at(k, u, v, 2, d, scratch);
                const double *S = d, *Sv = d + 3, *Svv = d + 6, *Su = d + 9, *Suv = d + 12, *Suu = d + 18;
                double r[3] = {S[0] - P[0], S[1] - P[1], S[2] - P[2]};
                double f = dot(r, Su), g = dot(r, Sv);
                double a = dot(Su, Su) + dot(r, Suu), b = dot(Su, Sv) + dot(r, Suv), c = dot(Sv, Sv) + dot(r, Svv);
                double det = a * c - b * b;
                if (!(det > 0) || !(a > 0)) {  // not a minimum's basin: Gauss-Newton
                    a = dot(Su, Su), b = dot(Su, Sv), c = dot(Sv, Sv);
                    det = a * c - b * b;
                    if (!(det > 0)) break;
                }
                double dU = -(c * f - b * g) / det, dV = -(a * g - b * f) / det;
                double nu = std::clamp(u + dU, k.du.first, k.du.second), nv = std::clamp(v + dV, k.dv.first, k.dv.second);
                bool done = std::fabs(nu - u) <= 1e-15 * (k.du.second - k.du.first) && std::fabs(nv - v) <= 1e-15 * (k.dv.second - k.dv.first);
                u = nu, v = nv;
                if (done) break;
            }
            derivs_at(k, u, v, 0, d, scratch);
            double dn = (d[0] - P[0]) * (d[0] - P[0]) + (d[1] - P[1]) * (d[1] - P[1]) + (d[2] - P[2]) * (d[2] - P[2]);
            if (best_d < dn) {
                u = su[best / sv.size()], v = sv[best % sv.size()];
                std::copy_n(&grid[3 * best], 3, d);
            }
            if (uv) uv[2 * q] = u, uv[2 * q + 1] = v;
            if (points) std::copy_n(d, 3, points + 3 * q);
        }
    });
}

}  // namespace of
