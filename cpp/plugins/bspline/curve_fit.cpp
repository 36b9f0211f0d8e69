#include "openflipper/plugins/bspline/curve_fit.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <cmath>

#include "openflipper/core/errors.h"
#include "openflipper/types/bspline_basis.h"

namespace of {

BSplineCurve fit_curve(std::span<const double> Q, int p, int count) {
    const size_t m1 = Q.size() / 3;  // number of points (m + 1)
    if (Q.size() % 3) throw InvalidInput("fit_curve: points must have shape (m, 3)");
    bspline::check_finite(Q, 3, "points");
    if (p < 1 || p > bspline::kMaxDegree) throw InvalidInput("fit_curve: degree must be in 1.." + std::to_string(bspline::kMaxDegree));
    if (count < p + 1) throw InvalidInput("fit_curve: degree " + std::to_string(p) + " needs count >= " + std::to_string(p + 1));
    if (size_t(count) > m1)
        throw InvalidInput("fit_curve: " + std::to_string(count) + " control points need at least as many points, got " + std::to_string(m1));
    // Chord-length parameters.
    std::vector<double> t(m1, 0.0);
    for (size_t k = 1; k < m1; ++k) {
        double dx = Q[3 * k] - Q[3 * k - 3], dy = Q[3 * k + 1] - Q[3 * k - 2], dz = Q[3 * k + 2] - Q[3 * k - 1];
        t[k] = t[k - 1] + std::sqrt(dx * dx + dy * dy + dz * dz);
    }
    if (!(t.back() > 0)) throw InvalidInput("fit_curve: all points coincide");
    for (double& x : t) x /= t.back();
    t.back() = 1.0;
    // Knots by averaging.
    const size_t n = size_t(count) - 1;  // last control point index
    BSplineCurve c;
    c.degree = p;
    c.knots.assign(n + size_t(p) + 2, 0.0);
    for (size_t i = n + 1; i < c.knots.size(); ++i) c.knots[i] = 1.0;
    const double d = double(m1) / double(n - size_t(p) + 1);
    for (size_t j = 1; j + size_t(p) <= n; ++j) {
        size_t i = size_t(double(j) * d);
        double alpha = double(j) * d - double(i);
        c.knots[size_t(p) + j] = (1 - alpha) * t[i - 1] + alpha * t[i];
    }
    c.points.assign(3 * (n + 1), 0.0);
    for (int k = 0; k < 3; ++k) {
        c.points[size_t(k)] = Q[size_t(k)];
        c.points[3 * n + size_t(k)] = Q[3 * (m1 - 1) + size_t(k)];
    }
    if (n >= 2 && m1 >= 3) {
        // Rows: points 1..m-1; columns: control points 1..n-1.
        const Eigen::Index rows = Eigen::Index(m1 - 2), cols = Eigen::Index(n - 1);
        std::vector<Eigen::Triplet<double>> entries;
        Eigen::MatrixXd R(rows, 3);
        double N[bspline::kMaxDegree + 1];
        for (size_t k = 1; k + 1 < m1; ++k) {
            size_t span = bspline::find_span(c.knots.data(), p, n + 1, t[k]);
            bspline::basis_functions(c.knots.data(), p, span, t[k], N);
            for (int d3 = 0; d3 < 3; ++d3) R(Eigen::Index(k - 1), d3) = Q[3 * k + size_t(d3)];
            for (int j = 0; j <= p; ++j) {
                size_t i = span - size_t(p) + size_t(j);
                if (i == 0 || i == n) {
                    for (int d3 = 0; d3 < 3; ++d3) R(Eigen::Index(k - 1), d3) -= N[j] * c.points[3 * i + size_t(d3)];
                } else {
                    entries.emplace_back(Eigen::Index(k - 1), Eigen::Index(i - 1), N[j]);
                }
            }
        }
        Eigen::SparseMatrix<double> A(rows, cols);
        A.setFromTriplets(entries.begin(), entries.end());
        Eigen::SparseMatrix<double> NtN = A.transpose() * A;
        Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(NtN);
        if (solver.info() != Eigen::Success)
            throw InvalidInput("fit_curve: the least-squares system is singular (too few distinct points for " + std::to_string(count) +
                               " control points)");
        Eigen::MatrixXd P = solver.solve(A.transpose() * R);
        if (solver.info() != Eigen::Success || !P.allFinite())
            throw InvalidInput("fit_curve: the least-squares system is singular (too few distinct points for " + std::to_string(count) +
                               " control points)");
        for (Eigen::Index i = 0; i < cols; ++i)
            for (int d3 = 0; d3 < 3; ++d3) c.points[3 * size_t(i + 1) + size_t(d3)] = P(i, d3);
    }
    c.validate();
    return c;
}

}  // namespace of
