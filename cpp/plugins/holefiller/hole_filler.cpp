#include "openflipper/plugins/holefiller/hole_filler.h"

#include "openflipper/plugins/holefiller/fairing.h"
#include "openflipper/plugins/holefiller/hole_triangulation.h"

namespace of::holes {

namespace {

void rollback(TriMesh& mesh, const std::vector<TriMesh::FaceHandle>& faces, size_t first_vertex) {
    for (auto f : faces) mesh.delete_face(f, false);
    for (size_t i = first_vertex; i < mesh.n_vertices(); ++i) mesh.delete_vertex(TriMesh::VertexHandle(int(i)), false);
}

}  // namespace

FillResult fill_loop(TriMesh& mesh, TriMesh::HalfedgeHandle h, OpenMesh::FPropHandleT<uint8_t> in, const FillOptions& opt,
                     const Progress& progress) {
    const std::vector<HH> loop = loop_of(mesh, h);
    const size_t nv0 = mesh.n_vertices(), ne0 = mesh.n_edges(), nf0 = mesh.n_faces();
    double target = 0;
    for (HH x : loop) target += mesh.calc_edge_length(x);
    target /= double(loop.size());

    FillResult r;
    const auto tris = triangulate(mesh, loop);
    std::vector<TriMesh::FaceHandle> added;
    for (const auto& t : tris) {
        auto f = mesh.add_face(t[0], t[1], t[2]);
        if (!f.is_valid()) break;
        added.push_back(f);
    }
    if (tris.empty() || added.size() != tris.size()) {
        rollback(mesh, added, nv0);
        return r;
    }
    for (auto f : added) mesh.property(in, f) = 1;

    algo::Region region{mesh, in, OpenMesh::EPropHandleT<uint8_t>()};
    if (opt.refine) {
        const double high = 4.0 / 3.0 * target, low = 4.0 / 5.0 * target;
        for (int it = 0; it < 5; ++it) {
            algo::split_long_edges(region, high, &progress, ne0);
            algo::collapse_short_edges(region, low, high, &progress, false, ne0);
            algo::equalize_valences(region, &progress, ne0);
            algo::tangential_relaxation(region, &progress, nv0);
        }
    }
    if (opt.fair) {
        std::vector<TriMesh::VertexHandle> free;
        for (size_t i = nv0; i < mesh.n_vertices(); ++i) {
            const TriMesh::VertexHandle v{int(i)};
            if (!mesh.status(v).deleted() && region.vertex(v)) free.push_back(v);
        }
        fair(mesh, free);
        if (opt.refine) algo::delaunay_flips(region, 10, ne0);
    }
    for (size_t i = nf0; i < mesh.n_faces(); ++i) {
        const TriMesh::FaceHandle f{int(i)};
        if (!mesh.status(f).deleted()) mesh.property(in, f) = 0, ++r.faces;
    }
    for (size_t i = nv0; i < mesh.n_vertices(); ++i) r.vertices += !mesh.status(TriMesh::VertexHandle(int(i))).deleted();
    r.filled = true;
    return r;
}

}  // namespace of::holes
