#include "openflipper/types/bspline_refine.h"

#include <algorithm>

#include "openflipper/core/errors.h"
#include "openflipper/types/bspline_basis.h"

namespace of::bspline {

namespace {

std::string num(double v) { return number_text(v); }

// dst = a * x + (1 - a) * y, rows of width w.
void blend(double* dst, double a, const double* x, const double* y, size_t w) {
    for (size_t d = 0; d < w; ++d) dst[d] = a * x[d] + (1.0 - a) * y[d];
}

// The spline with knots negated and reversed (same shape, reversed parameter).
KnotRows reversed(const KnotRows& c) {
    KnotRows r = c;
    std::reverse(r.knots.begin(), r.knots.end());
    for (double& u : r.knots) u = -u;
    for (size_t i = 0; i < c.size(); ++i)
        std::copy_n(&c.rows[(c.size() - 1 - i) * c.width], c.width, &r.rows[i * c.width]);
    return r;
}

// Clamps the start of the knot vector (see clamp).
KnotRows clamp_start(const KnotRows& c) {
    const int p = c.degree;
    const double a = c.knots[size_t(p)];
    KnotRows w = c;
    int m = multiplicity(w.knots, a);
    if (m < p) w = insert_knot(w, a, p - m), m = p;
    size_t f = size_t(std::find(w.knots.begin(), w.knots.end(), a) - w.knots.begin());
    size_t k = f + size_t(m) - 1;  // last index of a
    size_t r0 = k - size_t(p);     // first control row that counts on the domain
    if (r0 == 0 && f == 0) return w;
    KnotRows out;
    out.degree = p;
    out.width = w.width;
    out.knots.assign(size_t(p) + 1, a);
    out.knots.insert(out.knots.end(), w.knots.begin() + std::ptrdiff_t(k) + 1, w.knots.end());
    out.rows.assign(w.rows.begin() + std::ptrdiff_t(r0 * w.width), w.rows.end());
    return out;
}

}  // namespace

KnotRows insert_knot(const KnotRows& c, double u, int r) {
    const int p = c.degree;
    const size_t n = c.size(), w = c.width;
    check_knots(c.knots, p, n, "knots");
    if (r < 1) throw InvalidInput("insert_knot: times must be at least 1, got " + std::to_string(r));
    auto [a, b] = domain(c.knots, p);
    if (!(u >= a && u <= b))
        throw InvalidInput("insert_knot: u = " + num(u) + " is outside the domain [" + num(a) + ", " + num(b) + "]");
    const int s = multiplicity(c.knots, u);
    if (s + r > p)
        throw InvalidInput("insert_knot: the knot " + num(u) + " has multiplicity " + std::to_string(s) + "; degree " + std::to_string(p) +
                           " allows " + (s >= p ? "no more" : "at most " + std::to_string(p - s) + " more") + ", asked for " +
                           std::to_string(r));
    const auto& U = c.knots;
    const size_t k = size_t(std::upper_bound(U.begin(), U.end(), u) - U.begin()) - 1;  // U[k] <= u < U[k+1]
    KnotRows q;
    q.degree = p;
    q.width = w;
    q.knots.resize(U.size() + size_t(r));
    for (size_t i = 0; i <= k; ++i) q.knots[i] = U[i];
    for (int i = 1; i <= r; ++i) q.knots[k + size_t(i)] = u;
    for (size_t i = k + 1; i < U.size(); ++i) q.knots[i + size_t(r)] = U[i];
    q.rows.resize((n + size_t(r)) * w);
    auto Q = [&](size_t i) { return &q.rows[i * w]; };
    auto P = [&](size_t i) { return &c.rows[i * w]; };
    for (size_t i = 0; i + size_t(p) <= k; ++i) std::copy_n(P(i), w, Q(i));
    for (size_t i = k - size_t(s); i < n; ++i) std::copy_n(P(i), w, Q(i + size_t(r)));
    std::vector<double> R(size_t(p - s + 1) * w);
    for (int i = 0; i <= p - s; ++i) std::copy_n(P(k - size_t(p) + size_t(i)), w, &R[size_t(i) * w]);
    size_t L = 0;
    for (int j = 1; j <= r; ++j) {
        L = k - size_t(p) + size_t(j);
        for (int i = 0; i <= p - j - s; ++i) {
            double alpha = (u - U[L + size_t(i)]) / (U[size_t(i) + k + 1] - U[L + size_t(i)]);
            blend(&R[size_t(i) * w], alpha, &R[size_t(i + 1) * w], &R[size_t(i) * w], w);
        }
        std::copy_n(&R[0], w, Q(L));
        std::copy_n(&R[size_t(p - j - s) * w], w, Q(k + size_t(r) - size_t(j) - size_t(s)));
    }
    for (size_t i = L + 1; i + size_t(s) < k; ++i) std::copy_n(&R[(i - L) * w], w, Q(i));
    return q;
}

KnotRows refine(const KnotRows& c, std::span<const double> knots) {
    std::vector<double> x(knots.begin(), knots.end());
    std::sort(x.begin(), x.end());
    KnotRows out = c;
    for (size_t i = 0; i < x.size();) {
        size_t j = i;
        while (j < x.size() && x[j] == x[i]) ++j;
        out = insert_knot(out, x[i], int(j - i));
        i = j;
    }
    return out;
}

KnotRows clamp(const KnotRows& c) {
    check_knots(c.knots, c.degree, c.size(), "knots");
    if (is_clamped(c.knots, c.degree)) return c;
    return reversed(clamp_start(reversed(clamp_start(c))));
}

KnotRows elevate_degree(const KnotRows& in, int t) {
    if (t < 1) throw InvalidInput("elevate_degree: times must be at least 1, got " + std::to_string(t));
    if (in.degree + t > kMaxDegree)
        throw InvalidInput("elevate_degree: degree " + std::to_string(in.degree + t) + " is above the supported " + std::to_string(kMaxDegree));
    const KnotRows c = clamp(in);
    const int p = c.degree, ph = p + t, ph2 = ph / 2;
    const size_t w = c.width, n = c.size();
    const auto& U = c.knots;
    const size_t m = U.size() - 1;
    // Bezier degree elevation coefficients.
    std::vector<double> bezalfs(size_t(ph + 1) * size_t(p + 1), 0.0);
    auto BA = [&](int i, int j) -> double& { return bezalfs[size_t(i) * size_t(p + 1) + size_t(j)]; };
    BA(0, 0) = BA(ph, p) = 1.0;
    for (int i = 1; i <= ph2; ++i) {
        double inv = 1.0 / binomial(ph, i);
        for (int j = std::max(0, i - t); j <= std::min(p, i); ++j) BA(i, j) = inv * binomial(p, j) * binomial(t, i - j);
    }
    for (int i = ph2 + 1; i <= ph - 1; ++i)
        for (int j = std::max(0, i - t); j <= std::min(p, i); ++j) BA(i, j) = BA(ph - i, p - j);

    size_t distinct = 1;
    for (size_t i = 1; i < U.size(); ++i) distinct += U[i] != U[i - 1];
    std::vector<double> Uh(U.size() + distinct * size_t(t) + 1);
    std::vector<double> Qw((n + distinct * size_t(t) + 1) * w);
    std::vector<double> bpts(size_t(p + 1) * w), ebpts(size_t(ph + 1) * w);
    std::vector<double> next_bpts(size_t(std::max(p - 1, 1)) * w);
    std::vector<double> alfs(size_t(std::max(p - 1, 1)));
    auto Q = [&](size_t i) { return &Qw[i * w]; };
    auto B = [&](size_t i) { return &bpts[i * w]; };
    auto E = [&](size_t i) { return &ebpts[i * w]; };
    auto P = [&](size_t i) { return &c.rows[i * w]; };

    int mh = ph, kind = ph + 1, r = -1;
    size_t a = size_t(p), b = size_t(p) + 1, cind = 1;
    double ua = U[0];
    std::copy_n(P(0), w, Q(0));
    for (int i = 0; i <= ph; ++i) Uh[size_t(i)] = ua;
    for (int i = 0; i <= p; ++i) std::copy_n(P(size_t(i)), w, B(size_t(i)));
    while (b < m) {
        size_t i0 = b;
        while (b < m && U[b] == U[b + 1]) ++b;
        int mul = int(b - i0 + 1);
        mh += mul + t;
        double ub = U[b];
        int oldr = r;
        r = p - mul;
        int lbz = oldr > 0 ? (oldr + 2) / 2 : 1;
        int rbz = r > 0 ? ph - (r + 1) / 2 : ph;
        if (r > 0) {  // insert ub r times to get a Bezier segment
            double numer = ub - ua;
            for (int k = p; k > mul; --k) alfs[size_t(k - mul - 1)] = numer / (U[a + size_t(k)] - ua);
            for (int j = 1; j <= r; ++j) {
                int save = r - j, s = mul + j;
                for (int k = p; k >= s; --k) blend(B(size_t(k)), alfs[size_t(k - s)], B(size_t(k)), B(size_t(k - 1)), w);
                std::copy_n(B(size_t(p)), w, &next_bpts[size_t(save) * w]);
            }
        }
        for (int i = lbz; i <= ph; ++i) {  // elevate the Bezier segment
            double* e = E(size_t(i));
            std::fill_n(e, w, 0.0);
            for (int j = std::max(0, i - t); j <= std::min(p, i); ++j)
                for (size_t d = 0; d < w; ++d) e[d] += BA(i, j) * B(size_t(j))[d];
        }
        if (oldr > 1) {  // remove ua oldr - 1 times
            int first = kind - 2, last = kind;
            double den = ub - ua;
            double bet = (ub - Uh[size_t(kind - 1)]) / den;
            for (int tr = 1; tr < oldr; ++tr) {
                int i = first, j = last, kj = j - kind + 1;
                while (j - i > tr) {
                    if (i < int(cind)) {
                        double alf = (ub - Uh[size_t(i)]) / (ua - Uh[size_t(i)]);
                        blend(Q(size_t(i)), alf, Q(size_t(i)), Q(size_t(i - 1)), w);
                    }
                    if (j >= lbz) {
                        if (j - tr <= kind - ph + oldr) {
                            double gam = (ub - Uh[size_t(j - tr)]) / den;
                            blend(E(size_t(kj)), gam, E(size_t(kj)), E(size_t(kj + 1)), w);
                        } else {
                            blend(E(size_t(kj)), bet, E(size_t(kj)), E(size_t(kj + 1)), w);
                        }
                    }
                    ++i, --j, --kj;
                }
                --first, ++last;
            }
        }
        if (a != size_t(p))
            for (int i = 0; i < ph - oldr; ++i) Uh[size_t(kind++)] = ua;
        for (int j = lbz; j <= rbz; ++j) std::copy_n(E(size_t(j)), w, Q(cind++));
        if (b < m) {
            for (int j = 0; j < r; ++j) std::copy_n(&next_bpts[size_t(j) * w], w, B(size_t(j)));
            for (int j = r; j <= p; ++j) std::copy_n(P(b - size_t(p) + size_t(j)), w, B(size_t(j)));
            a = b++;
            ua = ub;
        } else {
            for (int i = 0; i <= ph; ++i) Uh[size_t(kind + i)] = ub;
        }
    }
    const size_t nh = size_t(mh - ph);  // control rows
    KnotRows out;
    out.degree = ph;
    out.width = w;
    out.knots.assign(Uh.begin(), Uh.begin() + std::ptrdiff_t(nh + size_t(ph) + 1));
    out.rows.assign(Qw.begin(), Qw.begin() + std::ptrdiff_t(nh * w));
    return out;
}

}  // namespace of::bspline
