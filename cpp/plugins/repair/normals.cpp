#include "openflipper/plugins/repair/normals.h"

#include <cmath>
#include <vector>

#include "openflipper/core/errors.h"

namespace of::repair {

using V3 = OpenMesh::Vec3d;

Weighting weighting_from(const std::string& name) {
    if (name == "uniform") return Weighting::Uniform;
    if (name == "area") return Weighting::Area;
    if (name == "angle") return Weighting::Angle;
    throw InvalidInput("unknown normal weighting '" + name + "' (uniform, area, angle)");
}

template <class Mesh>
void compute_normals(Mesh& mesh, Weighting w) {
    std::vector<V3> vn(mesh.n_vertices(), V3(0, 0, 0));
    std::vector<typename Mesh::VertexHandle> ring;
    for (auto f : mesh.faces()) {
        ring.assign(mesh.fv_begin(f), mesh.fv_end(f));
        const size_t k = ring.size();
        // Newell's vector: twice the area times the unit normal, for any planar polygon.
        V3 newell(0, 0, 0);
        for (size_t i = 0; i < k; ++i) newell += OpenMesh::cross(mesh.point(ring[i]), mesh.point(ring[(i + 1) % k]));
        const double len = newell.norm();
        const V3 n = len > 0 ? newell / len : V3(0, 0, 0);
        mesh.set_normal(f, n);
        for (size_t i = 0; i < k; ++i) {
            double weight = 1;
            if (w == Weighting::Area) {
                weight = 0.5 * len;
            } else if (w == Weighting::Angle) {
                const V3 a = mesh.point(ring[(i + 1) % k]) - mesh.point(ring[i]);
                const V3 b = mesh.point(ring[(i + k - 1) % k]) - mesh.point(ring[i]);
                weight = std::atan2(OpenMesh::cross(a, b).norm(), OpenMesh::dot(a, b));
            }
            vn[size_t(ring[i].idx())] += weight * n;
        }
    }
    for (auto v : mesh.vertices()) {
        V3 n = vn[size_t(v.idx())];
        double l = n.norm();
        mesh.set_normal(v, l > 0 ? n / l : V3(0, 0, 0));
    }
}

template void compute_normals<TriMesh>(TriMesh&, Weighting);
template void compute_normals<PolyMesh>(PolyMesh&, Weighting);

}  // namespace of::repair
