// meshcompare: Hausdorff and mean distance and normal deviation between two
// mesh objects, measured both ways on sampled points (as OpenFlipper's
// MeshCompare plug-in). Interfaces: Algorithm. Batch: yes.
#include <cmath>

#include "openflipper/core/job.h"
#include "openflipper/core/plugin_api.h"
#include "openflipper/plugins/algorithm_common/mesh_algorithm.h"
#include "openflipper/plugins/meshcompare/mesh_distance.h"

namespace {

using namespace of;
using algo::Vec3;

compare::Surface surface_arg(FunctionCall& c, const std::string& fn, const std::string& param) {
    auto soup = algo::visit_mesh_arg(c, fn, param, [](auto& obj) { return algo::triangle_soup(obj.mesh()); });
    if (soup.tris.empty()) throw InvalidInput(fn + ": '" + param + "' has no faces");
    for (size_t i = 0; i < soup.points.size(); ++i)
        for (int k = 0; k < 3; ++k)
            if (!std::isfinite(soup.points[i][k]))
                throw InvalidInput(fn + ": '" + param + "' has a non-finite coordinate at vertex " + std::to_string(i));
    return compare::make_surface(std::move(soup));
}

Value compare_meshes(FunctionCall& c) {
    const std::string fn = "meshcompare.compare";
    c.progress.report(0.0, "building trees");
    compare::Surface a = surface_arg(c, fn, "a"), b = surface_arg(c, fn, "b");
    const size_t n = size_t(c.get_int("samples"));
    const uint64_t seed = uint64_t(c.get_int("seed"));
    SubProgress first(c.progress, 0.05, 0.5), second(c.progress, 0.5, 1.0);
    compare::Directed ab = compare::directed_distance(a, b, n, seed, first);
    compare::Directed ba = compare::directed_distance(b, a, n, seed + 1, second);
    double total = double(ab.count + ba.count);
    return ValueDict{
        {"hausdorff", std::max(ab.max, ba.max)},
        {"mean", 0.5 * (ab.mean + ba.mean)},
        {"rms", std::sqrt((ab.rms * ab.rms * double(ab.count) + ba.rms * ba.rms * double(ba.count)) / total)},
        {"normal_deviation", 0.5 * (ab.normal_mean + ba.normal_mean)},
        {"normal_deviation_max", std::max(ab.normal_max, ba.normal_max)},
        {"a_to_b_max", ab.max},
        {"a_to_b_mean", ab.mean},
        {"b_to_a_max", ba.max},
        {"b_to_a_mean", ba.mean},
        {"a_samples", int64_t(ab.count)},
        {"b_samples", int64_t(ba.count)},
    };
}

Value vertex_distances(FunctionCall& c) {
    const std::string fn = "meshcompare.vertex_distances";
    std::vector<Vec3> points = algo::visit_mesh_arg(c, fn, "a", [](auto& obj) {
        std::vector<Vec3> p;
        for (auto vh : obj.mesh().vertices()) p.push_back(obj.mesh().point(vh));
        return p;
    });
    compare::Surface b = surface_arg(c, fn, "b");
    std::vector<double> out;
    out.reserve(points.size());
    for (size_t i = 0; i < points.size(); ++i) {
        if (i % 65536 == 0) c.progress.check_cancel(), c.progress.report(double(i) / double(points.size()), "distances");
        out.push_back(std::sqrt(b.tree.closest(points[i]).dist2));
    }
    return out;
}

void init(PluginContext& ctx) {
    ctx.info().description = "Distances between meshes: Hausdorff, mean, normal deviation";
    ctx.info().interfaces = {"Algorithm"};
    ctx.info().batch_ok = true;
    FunctionSpec f;
    f.plugin = "meshcompare";
    f.name = "compare";
    f.doc = "Point-to-surface distances both ways: every vertex of each mesh plus `samples` area-uniform random points "
            "on it, to the other surface (exact closest points). Returns a dict: 'hausdorff' (largest distance either "
            "way), 'mean' (average of the two directed means), 'rms', 'normal_deviation' (average of the two directed "
            "mean angles, in degrees, between a sample's interpolated vertex normal and the interpolated vertex normal "
            "at its closest point; normals are computed from the positions, area-weighted), 'normal_deviation_max', the "
            "directed 'a_to_b_max', 'a_to_b_mean', 'b_to_a_max', 'b_to_a_mean' and the sample counts. Unreferenced "
            "vertices are skipped. Deterministic for a seed.";
    f.changes_scene = false;
    f.long_running = true;
    f.params = {
        required_param("a", ValueType::Object, "first mesh (TriangleMesh or PolyMesh)"),
        required_param("b", ValueType::Object, "second mesh"),
        param("samples", ValueType::Int, "random surface samples per mesh besides its vertices (0: vertices only)",
              int64_t(100000))
            .range(0, 1e9),
        param("seed", ValueType::Int, "random seed of the samples", int64_t(0)).at_least(0),
    };
    f.fn = compare_meshes;
    ctx.add_function(f);

    FunctionSpec g;
    g.plugin = "meshcompare";
    g.name = "vertex_distances";
    g.doc = "Distance of every vertex of `a` to the surface of `b` (exact closest point), as a float64 array "
            "(a copy; e.g. for coloring `a` by its deviation).";
    g.changes_scene = false;
    g.long_running = true;
    g.params = {required_param("a", ValueType::Object, "mesh whose vertices are measured"),
                required_param("b", ValueType::Object, "reference surface")};
    g.fn = vertex_distances;
    ctx.add_function(g);
}

}  // namespace

OF_PLUGIN(init)
