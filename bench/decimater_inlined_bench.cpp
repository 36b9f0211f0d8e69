// The copies of OpenMesh internals in cpp/plugins/decimater/openmesh_inlined
// against OpenMesh's own functions, on the same input (why they exist:
// Debian's libOpenMeshCore runs these with assertions on), each side by side
// in one run:
//   legality  TriConnectivity::is_collapse_ok vs CollapseLegality, over every
//             halfedge of FILE;
//   heap      OpenMesh's DecimaterT vs HeapDecimaterT (which tests legality
//             with CollapseLegality), quadrics + flip test, halfedge collapses,
//             FILE -> FACES faces: the same collapses, so the same mesh;
//   sweeps    SweepDecimaterT with OpenMesh's collapse() vs with
//             collapse_halfedge, optimal placement, FILE -> FACES faces.
// Prints one JSON line: the fastest of REPEAT runs of each side, the ratio
// (OpenMesh's time / the copy's: > 1, the copy pays) and whether the sides
// agree.
//
// Build (from the repository root, after a build in build-dev):
//   c++ -O2 -std=c++20 -Icpp/plugins -Ibuild-dev/include bench/decimater_inlined_bench.cpp -lOpenMeshTools -lOpenMeshCore -ltbb \
//       -o build-dev/decimater_inlined_bench
//   build-dev/decimater_inlined_bench ../shared/data/meshes/armadillo.obj 2000 3
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "decimater/heap_decimater.h"
#include "decimater/openmesh_inlined/collapse.h"
#include "decimater/openmesh_inlined/collapse_legality.h"
#include "decimater/sweep_decimater.h"
#include "openflipper/types/mesh_traits.h"

using of::TriMesh;
using Clock = std::chrono::steady_clock;
namespace D = OpenMesh::Decimater;
namespace dec = of::decimation;

namespace {

// The fastest of `repeat` runs of fn(fresh copy of mesh); the last result in out.
template <class F>
double fastest(int repeat, const TriMesh& mesh, TriMesh& out, F&& fn) {
    double best = 1e300;
    for (int i = 0; i < repeat; ++i) {
        TriMesh m = mesh;  // copied before the clock starts
        const auto t = Clock::now();
        fn(m);
        best = std::min(best, std::chrono::duration<double>(Clock::now() - t).count());
        out = std::move(m);
    }
    return best;
}

bool same_points_and_faces(TriMesh a, TriMesh b) {
    a.garbage_collection(), b.garbage_collection();
    if (a.n_vertices() != b.n_vertices() || a.n_faces() != b.n_faces()) return false;
    for (auto v : a.vertices())
        if (a.point(v) != b.point(v)) return false;
    for (auto f : a.faces()) {
        auto ia = a.fv_range(f).begin(), ib = b.fv_range(f).begin();
        for (int k = 0; k < 3; ++k, ++ia, ++ib)
            if (*ia != *ib) return false;
    }
    return true;
}

template <class Dec>
void heap_decimate(TriMesh& m, size_t faces) {
    m.update_face_normals();
    Dec d(m);
    typename D::ModQuadricT<TriMesh>::Handle hq;
    typename D::ModNormalFlippingT<TriMesh>::Handle hf;
    d.add(hq), d.add(hf);
    d.module(hq).unset_max_err();
    d.initialize();
    d.decimate_to_faces(0, faces);
}

template <class Collapse>
void sweeps_decimate(TriMesh& m, size_t faces) {
    dec::SweepDecimaterT<TriMesh, Collapse> d(m);
    typename dec::ModQuadricPlacementT<TriMesh>::Handle hq;
    d.add(hq);
    d.module(hq).set_area_weighted(false);
    d.set_placement(&d.module(hq), true);
    d.initialize();
    d.decimate_to_faces(0, faces);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s FILE [FACES] [REPEAT]\n", argv[0]);
        return 2;
    }
    const size_t faces = argc > 2 ? size_t(std::atol(argv[2])) : 2000;
    const int repeat = argc > 3 ? std::atoi(argv[3]) : 3;
    TriMesh mesh;
    mesh.request_face_normals();
    if (!OpenMesh::IO::read_mesh(mesh, argv[1])) {
        std::fprintf(stderr, "cannot read %s\n", argv[1]);
        return 1;
    }
    TriMesh a, b;

    std::vector<char> om(mesh.n_halfedges()), ours(mesh.n_halfedges());
    const double t_legal_om = fastest(repeat, mesh, a, [&](TriMesh& m) {
        for (auto h : m.halfedges()) om[size_t(h.idx())] = m.is_collapse_ok(h);
    });
    const double t_legal_ours = fastest(repeat, mesh, a, [&](TriMesh& m) {
        dec::CollapseLegality<TriMesh> legal(m);
        for (auto h : m.halfedges()) ours[size_t(h.idx())] = legal(D::CollapseInfoT<TriMesh>(m, h));
    });
    size_t disagree = 0;
    for (size_t i = 0; i < om.size(); ++i) disagree += om[i] != ours[i];

    const double t_heap_om = fastest(repeat, mesh, a, [&](TriMesh& m) { heap_decimate<D::DecimaterT<TriMesh>>(m, faces); });
    const double t_heap_ours = fastest(repeat, mesh, b, [&](TriMesh& m) { heap_decimate<dec::HeapDecimaterT<TriMesh>>(m, faces); });
    const bool heap_same = same_points_and_faces(a, b);

    const double t_sweeps_om = fastest(repeat, mesh, a, [&](TriMesh& m) { sweeps_decimate<dec::OpenMeshCollapse>(m, faces); });
    const double t_sweeps_ours = fastest(repeat, mesh, b, [&](TriMesh& m) { sweeps_decimate<dec::InlinedCollapse>(m, faces); });
    const bool sweeps_same = same_points_and_faces(a, b);

    std::printf("{\"file\": \"%s\", \"faces\": %zu, \"halfedges\": %zu, "
                "\"legality\": {\"openmesh_s\": %.4f, \"inlined_s\": %.4f, \"ratio\": %.2f, \"disagree\": %zu}, "
                "\"heap\": {\"openmesh_s\": %.4f, \"inlined_s\": %.4f, \"ratio\": %.2f, \"same_mesh\": %s}, "
                "\"sweeps\": {\"openmesh_s\": %.4f, \"inlined_s\": %.4f, \"ratio\": %.2f, \"same_mesh\": %s}}\n",
                argv[1], faces, mesh.n_halfedges(), t_legal_om, t_legal_ours, t_legal_om / t_legal_ours, disagree, t_heap_om,
                t_heap_ours, t_heap_om / t_heap_ours, heap_same ? "true" : "false", t_sweeps_om, t_sweeps_ours,
                t_sweeps_om / t_sweeps_ours, sweeps_same ? "true" : "false");
    return 0;
}
