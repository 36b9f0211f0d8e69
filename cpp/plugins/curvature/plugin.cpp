// curvature: discrete mean, Gaussian and principal curvatures per vertex
// (Meyer et al. 2003) as numpy arrays, and vertex colors from them.
// Interfaces: Algorithm. Batch: yes.
#include <algorithm>
#include <cmath>

#include "openflipper/core/plugin_api.h"
#include "openflipper/plugins/algorithm_common/mesh_algorithm.h"
#include "openflipper/plugins/curvature/discrete_curvature.h"

namespace {

using namespace of;

std::vector<double> values(const curv::VertexCurvature& k, const std::string& kind) {
    if (kind == "mean") return k.mean;
    if (kind == "gaussian") return k.gaussian;
    if (kind == "area") return k.area;
    std::vector<double> out(k.mean.size());
    const double sign = kind == "max" ? 1.0 : -1.0;  // k1 = H + sqrt(H^2 - K), k2 = H - sqrt(H^2 - K)
    for (size_t i = 0; i < out.size(); ++i)
        out[i] = k.mean[i] + sign * std::sqrt(std::max(0.0, k.mean[i] * k.mean[i] - k.gaussian[i]));
    return out;
}

std::function<Value(FunctionCall&)> array_of(std::string kind, std::string fn) {
    return [kind, fn](FunctionCall& c) -> Value {
        auto& obj = algo::triangle_mesh_arg(c, fn);
        std::string k = kind.empty() ? c.get_string("which") : kind;
        return values(curv::vertex_curvature(obj.mesh()), k);
    };
}

// Diverging map: blue (negative) - white (0) - red (positive), clamped to +-limit.
OpenMesh::Vec4f diverging(double x, double limit) {
    float t = float(std::clamp(limit > 0 ? x / limit : 0.0, -1.0, 1.0));
    return t >= 0 ? OpenMesh::Vec4f(1, 1 - t, 1 - t, 1) : OpenMesh::Vec4f(1 + t, 1 + t, 1, 1);
}

Value colorize(FunctionCall& c) {
    const std::string fn = "curvature.colorize";
    auto& obj = algo::triangle_mesh_arg(c, fn);
    std::vector<double> v = values(curv::vertex_curvature(obj.mesh()), c.get_string("kind"));
    double limit;
    if (c.has("limit")) {
        limit = c.get_double("limit");
        if (limit <= 0) throw InvalidInput(fn + ": limit must be positive, got " + std::to_string(limit));
    } else {
        // The 95th percentile of |value|: a few spikes do not wash out the rest.
        std::vector<double> a(v.size());
        std::transform(v.begin(), v.end(), a.begin(), [](double x) { return std::abs(x); });
        if (a.empty()) throw InvalidInput(fn + ": the mesh has no vertices");
        auto nth = a.begin() + std::ptrdiff_t((a.size() - 1) * 95 / 100);
        std::nth_element(a.begin(), nth, a.end());
        limit = *nth;
    }
    algo::modify(c, obj, fn, UpdateType::Color, [&](TriangleMeshObject& work) {
        auto& mesh = work.mesh();
        mesh.request_vertex_colors();
        for (auto vh : mesh.vertices()) mesh.set_color(vh, diverging(v[size_t(vh.idx())], limit));
    });
    return limit;
}

FunctionSpec array_spec(std::string name, std::string doc, std::function<Value(FunctionCall&)> fn) {
    FunctionSpec f;
    f.plugin = "curvature";
    f.name = std::move(name);
    f.doc = std::move(doc) + " Returns a float64 array with one value per vertex (a copy).";
    f.changes_scene = false;
    f.params = {required_param("obj", ValueType::Object, "triangle mesh").of_type("TriangleMesh")};
    f.fn = std::move(fn);
    return f;
}

void init(PluginContext& ctx) {
    ctx.info().description = "Discrete curvature per vertex: mean, Gaussian, principal (Meyer et al. 2003)";
    ctx.info().interfaces = {"Algorithm"};
    ctx.info().batch_ok = true;
    ctx.add_function(array_spec("mean",
                                "Mean curvature H from the cotangent Laplace-Beltrami operator over mixed Voronoi areas, "
                                "signed by the angle-weighted normal (1/r on a sphere with outward faces).",
                                array_of("mean", "curvature.mean")));
    ctx.add_function(array_spec("gaussian",
                                "Gaussian curvature K: the angle defect over the mixed Voronoi area (1/r^2 on a sphere). "
                                "At boundary vertices the defect is pi - angle sum, so sum(K * area) = 2 pi chi.",
                                array_of("gaussian", "curvature.gaussian")));
    ctx.add_function(array_spec("vertex_areas", "The mixed Voronoi area of each vertex (they sum to the surface area).",
                                array_of("area", "curvature.vertex_areas")));
    FunctionSpec p = array_spec("principal", "Principal curvature k1 = H + sqrt(H^2 - K) ('max') or k2 ('min').",
                                array_of("", "curvature.principal"));
    p.params.push_back(param("which", ValueType::String, "'max' (k1) or 'min' (k2)", std::string("max")).one_of({"max", "min"}));
    ctx.add_function(p);

    FunctionSpec f;
    f.plugin = "curvature";
    f.name = "colorize";
    f.doc = "Sets vertex colors from a curvature: blue for negative, white for 0, red for positive, clamped to "
            "+-limit. Returns the limit used. Undoable.";
    f.params = {
        required_param("obj", ValueType::Object, "triangle mesh").of_type("TriangleMesh"),
        param("kind", ValueType::String, "which curvature", std::string("mean")).one_of({"mean", "gaussian", "max", "min"}),
        param("limit", ValueType::Double, "value shown fully saturated (default: 95th percentile of |value|)"),
    };
    f.fn = colorize;
    ctx.add_function(f);
}

}  // namespace

OF_PLUGIN(init)
