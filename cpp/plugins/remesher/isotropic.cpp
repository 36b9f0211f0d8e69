#include "openflipper/plugins/remesher/isotropic.h"

#include <string>

#include "openflipper/plugins/algorithm_common/triangle_tree.h"

namespace of::remesh {

Stats isotropic(algo::Region& region, const Options& opt, Progress& progress) {
    TriMesh& mesh = region.mesh;
    // The input surface, frozen: every iteration projects back onto it.
    algo::TriangleTree input;
    std::vector<algo::Vec3> input_normal;
    if (opt.project) {
        auto soup = algo::triangle_soup(mesh);
        input.build(soup.points, soup.tris);
        for (const auto& [a, b, c] : soup.tris) {
            auto n = OpenMesh::cross(soup.points[size_t(b)] - soup.points[size_t(a)], soup.points[size_t(c)] - soup.points[size_t(a)]);
            input_normal.push_back(n.normalize_cond());
        }
    }
    const double high = 4.0 / 3.0 * opt.edge_length, low = 4.0 / 5.0 * opt.edge_length;
    Stats st;
    for (int it = 0; it < opt.iterations; ++it) {
        auto step = [&](double part, const char* what) {
            progress.check_cancel();
            progress.report((it + part) / opt.iterations, "iteration " + std::to_string(it + 1) + ": " + what);
        };
        step(0.0, "split");
        st.splits += algo::split_long_edges(region, high, &progress);
        step(0.3, "collapse");
        st.collapses += algo::collapse_short_edges(region, low, high, &progress);
        step(0.6, "flip");
        st.flips += algo::equalize_valences(region, &progress);
        step(0.75, "relax");
        algo::tangential_relaxation(region, &progress);
        if (opt.project) {
            step(0.9, "project");
            mesh.update_face_normals();
            mesh.update_vertex_normals();
            // Onto the closest input triangle facing the same way: a vertex
            // near a thin part must not land on its other side.
            for (auto v : mesh.vertices()) {
                if (!region.vertex(v)) continue;
                const auto n = mesh.normal(v);
                auto hit = input.closest_if(mesh.point(v), [&](int32_t t) { return OpenMesh::dot(input_normal[size_t(t)], n) > 0; });
                if (hit.triangle < 0) hit = input.closest(mesh.point(v));
                if (hit.triangle >= 0) mesh.set_point(v, hit.point);
            }
        }
    }
    mesh.garbage_collection();
    return st;
}

}  // namespace of::remesh
