#include "openflipper/plugins/holefiller/fairing.h"

#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#include <unordered_map>

namespace of::holes {

bool fair(TriMesh& mesh, const std::vector<TriMesh::VertexHandle>& free_vertices) {
    const size_t n = free_vertices.size();
    if (n == 0) return true;
    std::unordered_map<int, int> unknown;  // vertex index -> row
    for (size_t i = 0; i < n; ++i) unknown[free_vertices[i].idx()] = int(i);

    // Umbrella L(v) = mean of the neighbours - v, as weights per vertex.
    auto umbrella = [&](TriMesh::VertexHandle v, double scale, std::unordered_map<int, double>& acc) {
        double k = double(mesh.valence(v));
        for (auto w : mesh.vv_range(v)) acc[w.idx()] += scale / k;
        acc[v.idx()] -= scale;
    };
    std::vector<Eigen::Triplet<double>> entries;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(Eigen::Index(n), 3);
    std::unordered_map<int, double> row;
    for (size_t i = 0; i < n; ++i) {
        // L(L(v)) = mean over neighbours w of L(w) - L(v).
        row.clear();
        const auto v = free_vertices[i];
        const double k = double(mesh.valence(v));
        for (auto w : mesh.vv_range(v)) umbrella(w, 1.0 / k, row);
        umbrella(v, -1.0, row);
        for (const auto& [idx, c] : row) {
            auto it = unknown.find(idx);
            if (it != unknown.end()) {
                entries.emplace_back(Eigen::Index(i), it->second, c);
            } else {
                const auto q = mesh.point(TriMesh::VertexHandle(idx));
                for (int d = 0; d < 3; ++d) rhs(Eigen::Index(i), d) -= c * q[d];
            }
        }
    }
    const Eigen::Index rows = Eigen::Index(n);
    Eigen::SparseMatrix<double> A(rows, rows);
    A.setFromTriplets(entries.begin(), entries.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> solver;
    solver.compute(A);
    if (solver.info() != Eigen::Success) return false;
    Eigen::MatrixXd x = solver.solve(rhs);
    if (solver.info() != Eigen::Success || !x.allFinite()) return false;
    for (size_t i = 0; i < n; ++i)
        mesh.set_point(free_vertices[i], TriMesh::Point(x(Eigen::Index(i), 0), x(Eigen::Index(i), 1), x(Eigen::Index(i), 2)));
    return true;
}

}  // namespace of::holes
