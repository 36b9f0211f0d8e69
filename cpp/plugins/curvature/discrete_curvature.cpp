#include "openflipper/plugins/curvature/discrete_curvature.h"

#include <cmath>
#include <numbers>

namespace of::curv {

using V3 = OpenMesh::Vec3d;

VertexCurvature vertex_curvature(const TriMesh& mesh) {
    const size_t n = mesh.n_vertices();
    VertexCurvature out;
    out.mean.assign(n, 0.0);
    out.gaussian.assign(n, 0.0);
    out.area.assign(n, 0.0);
    std::vector<V3> lap(n, V3(0, 0, 0)), normal(n, V3(0, 0, 0));
    std::vector<double> angle_sum(n, 0.0);
    for (auto fh : mesh.faces()) {
        int idx[3];
        V3 p[3];
        int k = 0;
        for (auto vh : mesh.fv_range(fh)) idx[k] = vh.idx(), p[k] = mesh.point(vh), ++k;
        const V3 fn = OpenMesh::cross(p[1] - p[0], p[2] - p[0]);
        const double area = 0.5 * fn.norm();
        if (area <= 0) continue;  // degenerate: no angles, no area
        const V3 unit = fn / (2 * area);
        double ang[3], cot[3];
        for (int i = 0; i < 3; ++i) {
            const V3 e1 = p[(i + 1) % 3] - p[i], e2 = p[(i + 2) % 3] - p[i];
            const double s = OpenMesh::cross(e1, e2).norm(), c = OpenMesh::dot(e1, e2);
            ang[i] = std::atan2(s, c);
            cot[i] = c / s;
        }
        for (int i = 0; i < 3; ++i) {
            const int j = (i + 1) % 3, l = (i + 2) % 3;  // the edges at corner i are (i, j) and (i, l)
            const size_t vi = size_t(idx[i]);
            // Edge (i, j) is opposite corner l; edge (i, l) is opposite corner j.
            lap[vi] += cot[l] * (p[j] - p[i]) + cot[j] * (p[l] - p[i]);
            angle_sum[vi] += ang[i];
            normal[vi] += ang[i] * unit;  // angle-weighted normal
            // Mixed area: the Voronoi part for non-obtuse triangles, else a fixed split.
            double a;
            if (ang[0] <= std::numbers::pi / 2 && ang[1] <= std::numbers::pi / 2 && ang[2] <= std::numbers::pi / 2)
                a = ((p[j] - p[i]).sqrnorm() * cot[l] + (p[l] - p[i]).sqrnorm() * cot[j]) / 8;
            else
                a = ang[i] > std::numbers::pi / 2 ? area / 2 : area / 4;
            out.area[vi] += a;
        }
    }
    for (auto vh : mesh.vertices()) {
        const size_t v = size_t(vh.idx());
        const double a = out.area[v];
        if (a <= 0) continue;
        const double full = mesh.is_boundary(vh) ? std::numbers::pi : 2 * std::numbers::pi;
        out.gaussian[v] = (full - angle_sum[v]) / a;
        const double nl = normal[v].norm();
        // lap = sum over edges of (cot a + cot b)(x_j - x_i); lap / 2A = Laplace-Beltrami x = -2 H n.
        if (nl > 0) out.mean[v] = -OpenMesh::dot(lap[v] / (2 * a), normal[v] / nl) / 2;
    }
    return out;
}

}  // namespace of::curv
