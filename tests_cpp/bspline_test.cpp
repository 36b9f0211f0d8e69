// B-spline kernels against independent references: the Cox-de Boor
// recursion summed over all basis functions (brute force), the derivative
// of a B-spline as a B-spline of one degree less, finite differences, the
// analytic circle, dense brute-force searches.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "openflipper/core/errors.h"
#include "openflipper/types/bspline_basis.h"
#include "openflipper/types/bspline_edit.h"
#include "openflipper/types/bspline_objects.h"
#include "openflipper/types/bspline_tessellate.h"

using namespace of;

namespace {

// N_{i,p}(t) by the recursion (0/0 = 0), spans [U_i, U_i+1); at the
// domain's end U_n the left limit, (U_i, U_i+1].
double cox_de_boor(const std::vector<double>& U, size_t i, int p, double t, size_t n) {
    if (p == 0) {
        if (t == U[n]) return U[i] < t && t <= U[i + 1] ? 1.0 : 0.0;
        return U[i] <= t && t < U[i + 1] ? 1.0 : 0.0;
    }
    double a = 0, b = 0;
    if (U[i + size_t(p)] > U[i]) a = (t - U[i]) / (U[i + size_t(p)] - U[i]) * cox_de_boor(U, i, p - 1, t, n);
    if (U[i + size_t(p) + 1] > U[i + 1]) b = (U[i + size_t(p) + 1] - t) / (U[i + size_t(p) + 1] - U[i + 1]) * cox_de_boor(U, i + 1, p - 1, t, n);
    return a + b;
}

std::array<double, 3> brute_point(const BSplineCurve& c, double t) {
    std::array<double, 4> acc{};
    for (size_t i = 0; i < c.size(); ++i) {
        double N = cox_de_boor(c.knots, i, c.degree, t, c.size());
        double w = c.rational() ? c.weights[i] : 1.0;
        for (int d = 0; d < 3; ++d) acc[size_t(d)] += N * w * c.points[i * 3 + size_t(d)];
        acc[3] += N * w;
    }
    return {acc[0] / acc[3], acc[1] / acc[3], acc[2] / acc[3]};
}

BSplineCurve random_curve(std::mt19937& rng, int p, size_t n, bool clamped, bool rational, bool repeats) {
    std::uniform_real_distribution<double> coord(-1, 1), weight(0.3, 2.0);
    BSplineCurve c;
    c.degree = p;
    size_t m = n + size_t(p) + 1;
    std::vector<double> U;
    if (clamped) {
        U.assign(size_t(p) + 1, 0.0);
        size_t inner = n - size_t(p) - 1;
        for (size_t i = 1; i <= inner; ++i) U.push_back(double(i) / double(inner + 1));
        if (repeats && inner >= 3) U[size_t(p) + 2] = U[size_t(p) + 1];  // a double interior knot
        U.insert(U.end(), size_t(p) + 1, 1.0);
    } else {
        for (size_t i = 0; i < m; ++i) U.push_back(double(i) + 0.25 * coord(rng));
        std::sort(U.begin(), U.end());
        if (repeats) U[size_t(p) + 2] = U[size_t(p) + 1];
    }
    c.knots = U;
    for (size_t i = 0; i < n * 3; ++i) c.points.push_back(coord(rng));
    if (rational)
        for (size_t i = 0; i < n; ++i) c.weights.push_back(weight(rng));
    c.validate();
    return c;
}

std::vector<double> samples(const BSplineCurve& c, size_t k) {
    auto [a, b] = c.domain();
    std::vector<double> t(k);
    for (size_t i = 0; i < k; ++i) t[i] = a + (b - a) * double(i) / double(k - 1);
    return t;
}

double max_deviation(const BSplineCurve& a, const BSplineCurve& b, size_t k) {
    auto t = samples(a, k);
    std::vector<double> pa(k * 3), pb(k * 3);
    evaluate(a, t, pa.data());
    evaluate(b, t, pb.data());
    double worst = 0;
    for (size_t i = 0; i < k * 3; ++i) worst = std::max(worst, std::fabs(pa[i] - pb[i]));
    return worst;
}

// The rational quadratic unit circle: 9 control points, 4 double interior knots.
BSplineCurve nurbs_circle() {
    const double s = std::sqrt(0.5);
    BSplineCurve c;
    c.degree = 2;
    c.knots = {0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1};
    c.points = {1, 0, 0, 1, 1, 0, 0, 1, 0, -1, 1, 0, -1, 0, 0, -1, -1, 0, 0, -1, 0, 1, -1, 0, 1, 0, 0};
    c.weights = {1, s, 1, s, 1, s, 1, s, 1};
    return c;
}

struct Case {
    int p;
    size_t n;
    bool clamped, rational, repeats;
};
const Case kCases[] = {{1, 4, true, false, false}, {2, 7, true, true, true}, {3, 9, true, false, true}, {3, 8, false, false, false},
                       {4, 10, false, true, true}, {5, 12, true, true, false}, {2, 5, false, true, false}};

}  // namespace

TEST(BSplineBasis, MatchesCoxDeBoorAndSumsToOne) {
    std::mt19937 rng(1);
    for (const Case& k : kCases) {
        BSplineCurve c = random_curve(rng, k.p, k.n, k.clamped, false, k.repeats);
        for (double t : samples(c, 101)) {
            size_t span = bspline::find_span(c.knots.data(), c.degree, c.size(), t);
            double N[bspline::kMaxDegree + 1];
            bspline::basis_functions(c.knots.data(), c.degree, span, t, N);
            double sum = 0;
            for (int j = 0; j <= c.degree; ++j) {
                EXPECT_NEAR(N[j], cox_de_boor(c.knots, span - size_t(c.degree) + size_t(j), c.degree, t, c.size()), 1e-13);
                sum += N[j];
            }
            EXPECT_NEAR(sum, 1.0, 1e-14);
        }
    }
}

TEST(BSplineCurve, EvaluationMatchesTheRecursion) {
    std::mt19937 rng(2);
    for (const Case& k : kCases) {
        BSplineCurve c = random_curve(rng, k.p, k.n, k.clamped, k.rational, k.repeats);
        auto t = samples(c, 257);
        std::vector<double> out(t.size() * 3);
        evaluate(c, t, out.data());
        for (size_t i = 0; i < t.size(); ++i) {
            auto ref = brute_point(c, t[i]);
            for (int d = 0; d < 3; ++d) EXPECT_NEAR(out[i * 3 + size_t(d)], ref[size_t(d)], 1e-12) << "p=" << k.p << " t=" << t[i];
        }
    }
}

TEST(BSplineCurve, DerivativeIsTheSplineOfDifferences) {
    // C' = sum_i N_{i,p-1} Q_i, Q_i = p (P_{i+1} - P_i) / (u_{i+p+1} - u_{i+1}) (P&T eq. 3.8).
    std::mt19937 rng(3);
    for (const Case& k : kCases) {
        if (k.rational || k.p < 2) continue;
        BSplineCurve c = random_curve(rng, k.p, k.n, k.clamped, false, k.repeats);
        BSplineCurve d;
        d.degree = c.degree - 1;
        d.knots.assign(c.knots.begin() + 1, c.knots.end() - 1);
        for (size_t i = 0; i + 1 < c.size(); ++i) {
            double den = c.knots[i + size_t(c.degree) + 1] - c.knots[i + 1];
            for (int a = 0; a < 3; ++a) d.points.push_back(den > 0 ? c.degree * (c.points[(i + 1) * 3 + size_t(a)] - c.points[i * 3 + size_t(a)]) / den : 0.0);
        }
        auto t = samples(c, 199);
        std::vector<double> ders(t.size() * 9);
        derivatives(c, t, 2, ders.data());
        for (size_t i = 0; i < t.size(); ++i) {
            auto ref = brute_point(d, t[i]);
            for (int a = 0; a < 3; ++a) EXPECT_NEAR(ders[i * 9 + 3 + size_t(a)], ref[size_t(a)], 1e-10);
        }
    }
}

TEST(BSplineCurve, RationalDerivativesMatchFiniteDifferences) {
    std::mt19937 rng(4);
    BSplineCurve c = random_curve(rng, 3, 9, true, true, false);
    std::vector<double> t = {0.1, 0.25, 0.41, 0.58, 0.9};  // away from the knots (i / 6): the curve is smooth there
    std::vector<double> d(t.size() * 9), plus(t.size() * 3), minus(t.size() * 3), mid(t.size() * 3);
    derivatives(c, t, 2, d.data());
    evaluate(c, t, mid.data());
    for (int order : {1, 2}) {
        const double h = order == 1 ? 1e-6 : 1e-4;
        std::vector<double> tp(t), tm(t);
        for (auto& x : tp) x += h;
        for (auto& x : tm) x -= h;
        evaluate(c, tp, plus.data());
        evaluate(c, tm, minus.data());
        for (size_t i = 0; i < t.size(); ++i)
            for (size_t a = 0; a < 3; ++a) {
                size_t k = i * 3 + a;
                double fd = order == 1 ? (plus[k] - minus[k]) / (2 * h) : (plus[k] - 2 * mid[k] + minus[k]) / (h * h);
                double got = d[i * 9 + size_t(order) * 3 + a];
                EXPECT_NEAR(got, fd, 1e-5 * std::max(1.0, std::fabs(got))) << "order " << order;
            }
    }
}

TEST(BSplineCurve, RationalQuadraticCircleLiesOnTheCircle) {
    BSplineCurve c = nurbs_circle();
    auto t = samples(c, 10000);
    std::vector<double> p(t.size() * 3);
    evaluate(c, t, p.data());
    for (size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(std::hypot(p[i * 3], p[i * 3 + 1]), 1.0, 1e-12);
    EXPECT_NEAR(arc_length(c, 0, 1), 2 * std::numbers::pi, 1e-10);
    EXPECT_NEAR(arc_length(c, 0, 0.25), std::numbers::pi / 2, 1e-10);
}

TEST(BSplineEdit, KnotInsertionRefinementAndElevationKeepTheShape) {
    std::mt19937 rng(5);
    for (const Case& k : kCases) {
        BSplineCurve c = random_curve(rng, k.p, k.n, k.clamped, k.rational, k.repeats);
        auto [a, b] = c.domain();
        BSplineCurve ins = insert_knot(c, a + 0.37 * (b - a), std::min(2, k.p));
        EXPECT_EQ(ins.size(), c.size() + size_t(std::min(2, k.p)));
        EXPECT_LE(max_deviation(c, ins, 10000), 1e-12);
        std::vector<double> knots = uniform_refinement(c.knots, c.degree, 4);
        BSplineCurve ref = refine(c, knots);
        EXPECT_EQ(ref.knots.size(), c.knots.size() + knots.size());
        EXPECT_LE(max_deviation(c, ref, 10000), 1e-12);
        for (int times : {1, 2}) {
            BSplineCurve el = elevate_degree(c, times);
            EXPECT_EQ(el.degree, c.degree + times);
            EXPECT_LE(max_deviation(c, el, 10000), 1e-12) << "p=" << k.p << " clamped=" << k.clamped;
            EXPECT_TRUE(bspline::is_clamped(el.knots, el.degree));
            // Every distinct knot gains `times` in multiplicity (the ends stay p + 1 + times).
            BSplineCurve cl = curve_from_rows(bspline::clamp(as_rows(c)));
            size_t distinct = 1;
            for (size_t i = 1; i < cl.knots.size(); ++i) distinct += cl.knots[i] != cl.knots[i - 1];
            EXPECT_EQ(el.knots.size(), cl.knots.size() + distinct * size_t(times));
        }
    }
    BSplineCurve circle = elevate_degree(nurbs_circle(), 1);
    auto t = samples(circle, 10000);
    std::vector<double> p(t.size() * 3);
    evaluate(circle, t, p.data());
    for (size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(std::hypot(p[i * 3], p[i * 3 + 1]), 1.0, 1e-12);
}

TEST(BSplineEdit, BadInsertionsAreRefused) {
    BSplineCurve c = nurbs_circle();
    EXPECT_THROW(insert_knot(c, 1.5), InvalidInput);   // outside the domain
    EXPECT_THROW(insert_knot(c, 0.25, 1), InvalidInput);  // already multiplicity 2 = degree
    EXPECT_THROW(insert_knot(c, 0.3, 3), InvalidInput);   // would exceed the degree
    EXPECT_THROW(insert_knot(c, 0.0), InvalidInput);      // clamped end
    try {
        insert_knot(c, 0.25, 1);
    } catch (const InvalidInput& e) {
        EXPECT_NE(std::string(e.what()).find("multiplicity 2"), std::string::npos) << e.what();
    }
}

TEST(BSplineCurve, BadDefinitionsNameTheProblem) {
    auto message = [](const BSplineCurve& c) {
        try {
            c.validate();
        } catch (const InvalidInput& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    BSplineCurve c = nurbs_circle();
    BSplineCurve bad = c;
    bad.knots[5] = 0.1;
    EXPECT_NE(message(bad).find("non-decreasing"), std::string::npos) << message(bad);
    bad = c;
    bad.knots.pop_back();
    EXPECT_NE(message(bad).find("n + p + 1 = 12"), std::string::npos) << message(bad);
    bad = c;
    bad.weights[3] = 0;
    EXPECT_NE(message(bad).find("weights[3]"), std::string::npos) << message(bad);
    bad = c;
    bad.degree = 0;
    EXPECT_NE(message(bad).find("degree must be at least 1"), std::string::npos);
    bad.degree = 9;
    EXPECT_NE(message(bad).find("at least 10 control points"), std::string::npos) << message(bad);
    std::vector<double> t = {1.5}, out(3);
    EXPECT_THROW(evaluate(c, t, out.data()), InvalidInput);
}

TEST(BSplineCurve, ClosestPointsAgreeWithADenseSearch) {
    std::mt19937 rng(6);
    BSplineCurve c = random_curve(rng, 3, 10, true, true, false);
    auto t = samples(c, 200001);
    std::vector<double> dense(t.size() * 3);
    evaluate(c, t, dense.data());
    std::uniform_real_distribution<double> coord(-1.2, 1.2);
    std::vector<double> q;
    for (int i = 0; i < 30; ++i) q.push_back(coord(rng));
    std::vector<double> params(10), pts(30);
    closest_points(c, q, params.data(), pts.data());
    for (size_t i = 0; i < 10; ++i) {
        double best = 1e300;
        for (size_t k = 0; k < t.size(); ++k) {
            double d = std::pow(dense[k * 3] - q[i * 3], 2) + std::pow(dense[k * 3 + 1] - q[i * 3 + 1], 2) + std::pow(dense[k * 3 + 2] - q[i * 3 + 2], 2);
            best = std::min(best, d);
        }
        double got = std::pow(pts[i * 3] - q[i * 3], 2) + std::pow(pts[i * 3 + 1] - q[i * 3 + 1], 2) + std::pow(pts[i * 3 + 2] - q[i * 3 + 2], 2);
        EXPECT_LE(std::sqrt(got), std::sqrt(best) + 1e-9);
    }
    // A point on the curve maps back to its parameter.
    std::vector<double> on(3), back(1);
    std::vector<double> t0 = {0.4321};
    evaluate(c, t0, on.data());
    closest_points(c, on, back.data(), nullptr);
    EXPECT_NEAR(back[0], 0.4321, 1e-10);
}

namespace {

BSplineSurface random_surface(std::mt19937& rng, int p, int q, size_t nu, size_t nv, bool rational) {
    std::uniform_real_distribution<double> coord(-1, 1), weight(0.5, 2.0);
    BSplineSurface s;
    s.degree_u = p, s.degree_v = q, s.n_u = nu, s.n_v = nv;
    auto knots = [](size_t n, int d) {
        std::vector<double> U(size_t(d) + 1, 0.0);
        for (size_t i = 1; i < n - size_t(d); ++i) U.push_back(double(i) / double(n - size_t(d)));
        U.insert(U.end(), size_t(d) + 1, 1.0);
        return U;
    };
    s.knots_u = knots(nu, p), s.knots_v = knots(nv, q);
    for (size_t i = 0; i < nu * nv; ++i)
        for (int d = 0; d < 3; ++d) s.points.push_back(double(i / nv) * (d == 0) + double(i % nv) * (d == 1) + 0.3 * coord(rng));
    if (rational)
        for (size_t i = 0; i < nu * nv; ++i) s.weights.push_back(weight(rng));
    s.validate();
    return s;
}

std::array<double, 3> brute_point(const BSplineSurface& s, double u, double v) {
    std::array<double, 4> acc{};
    for (size_t i = 0; i < s.n_u; ++i)
        for (size_t j = 0; j < s.n_v; ++j) {
            double N = cox_de_boor(s.knots_u, i, s.degree_u, u, s.n_u) * cox_de_boor(s.knots_v, j, s.degree_v, v, s.n_v);
            double w = s.rational() ? s.weights[i * s.n_v + j] : 1.0;
            for (int d = 0; d < 3; ++d) acc[size_t(d)] += N * w * s.points[(i * s.n_v + j) * 3 + size_t(d)];
            acc[3] += N * w;
        }
    return {acc[0] / acc[3], acc[1] / acc[3], acc[2] / acc[3]};
}

}  // namespace

TEST(BSplineSurface, GridPairsAndRecursionAgree) {
    std::mt19937 rng(7);
    for (bool rational : {false, true}) {
        BSplineSurface s = random_surface(rng, 3, 2, 7, 5, rational);
        std::vector<double> u = {0, 0.1, 0.5, 0.77, 1}, v = {0, 0.3, 0.31, 0.9, 1, 0.5};
        std::vector<double> grid(u.size() * v.size() * 3);
        evaluate_grid(s, u, v, grid.data());
        std::vector<double> pu, pv;
        for (double a : u)
            for (double b : v) pu.push_back(a), pv.push_back(b);
        std::vector<double> pairs(pu.size() * 3);
        evaluate(s, pu, pv, pairs.data());
        for (size_t i = 0; i < pu.size(); ++i) {
            auto ref = brute_point(s, pu[i], pv[i]);
            for (int d = 0; d < 3; ++d) {
                EXPECT_NEAR(grid[i * 3 + size_t(d)], ref[size_t(d)], 1e-12);
                EXPECT_NEAR(pairs[i * 3 + size_t(d)], ref[size_t(d)], 1e-12);
            }
        }
        // Partial derivatives against central differences.
        std::vector<double> du = {0.4}, dv = {0.6}, d(2 * 2 * 3);
        derivatives(s, du, dv, 1, d.data());
        const double h = 1e-6;
        auto P = [&](double a, double b) { return brute_point(s, a, b); };
        for (int k = 0; k < 3; ++k) {
            EXPECT_NEAR(d[6 + size_t(k)], (P(0.4 + h, 0.6)[size_t(k)] - P(0.4 - h, 0.6)[size_t(k)]) / (2 * h), 1e-6);
            EXPECT_NEAR(d[3 + size_t(k)], (P(0.4, 0.6 + h)[size_t(k)] - P(0.4, 0.6 - h)[size_t(k)]) / (2 * h), 1e-6);
        }
    }
}

TEST(BSplineSurface, EditsKeepTheSurface) {
    std::mt19937 rng(8);
    BSplineSurface s = random_surface(rng, 3, 2, 6, 5, true);
    std::vector<double> u, v;
    for (int i = 0; i <= 100; ++i) u.push_back(i / 100.0), v.push_back(i / 100.0);
    std::vector<double> ref(u.size() * v.size() * 3), got(ref.size());
    evaluate_grid(s, u, v, ref.data());
    for (auto edited : {insert_knot(s, 0, 0.3, 2), insert_knot(s, 1, 0.45, 1), elevate_degree(s, 0, 1), elevate_degree(s, 1, 2),
                        refine(s, 1, uniform_refinement(s.knots_v, s.degree_v, 3))}) {
        evaluate_grid(edited, u, v, got.data());
        double worst = 0;
        for (size_t i = 0; i < ref.size(); ++i) worst = std::max(worst, std::fabs(ref[i] - got[i]));
        EXPECT_LE(worst, 1e-12);
    }
}

TEST(BSplineTessellate, PlanarPatchAreaAndWelding) {
    // A bilinear unit square as a bicubic surface (degree-elevated), and a
    // patch with a collapsed edge (a pole).
    BSplineSurface s;
    s.degree_u = s.degree_v = 1, s.n_u = s.n_v = 2;
    s.knots_u = s.knots_v = {0, 0, 1, 1};
    s.points = {0, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0};
    s = elevate_degree(elevate_degree(s, 0, 2), 1, 2);
    MeshArrays m = tessellate(s, 1e-3);
    double area = 0;
    for (size_t f = 0; f + 1 < m.face_offsets.size(); ++f) {
        const double* a = &m.points[3 * m.face_indices[m.face_offsets[f]]];
        const double* b = &m.points[3 * m.face_indices[m.face_offsets[f] + 1]];
        const double* c = &m.points[3 * m.face_indices[m.face_offsets[f] + 2]];
        area += 0.5 * std::fabs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
    }
    EXPECT_NEAR(area, 1.0, 1e-12);
    for (size_t i = 0; i < m.n_vertices(); ++i) EXPECT_NEAR(std::fabs(m.vertex_normals[3 * i + 2]), 1.0, 1e-12);
    BSplineSurface cone = s;
    for (size_t j = 0; j < cone.n_v; ++j) cone.points[j * 3] = 0, cone.points[j * 3 + 1] = 0.5;  // row 0 collapses
    MeshArrays c = tessellate(cone, std::vector<double>{0, 0.5, 1}, std::vector<double>{0, 0.5, 1});
    EXPECT_EQ(c.n_vertices(), 7u);                // 9 grid points, the 3 of row 0 welded into one
    EXPECT_EQ(c.face_offsets.size() - 1, 6u);     // 8 triangles, 2 degenerate at the pole dropped
}
