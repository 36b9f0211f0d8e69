// subdivider: uniform subdivision with OpenMesh's Subdivider: Loop (1987),
// sqrt3 (Kobbelt 2000), interpolating sqrt3 (Labsik & Greiner 2000),
// modified butterfly (Zorin et al. 1996), Catmull-Clark (poly meshes),
// longest-edge splitting and midpoint. Interfaces: Algorithm. Batch: yes.

#include "openflipper/core/plugin_api.h"
#include "openflipper/core/progress.h"
#include "openflipper/plugins/algorithm_common/mesh_algorithm.h"

#include <OpenMesh/Tools/Subdivider/Uniform/CatmullClarkT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/LongestEdgeT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/LoopT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/MidpointT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/ModifiedButterFlyT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/Sqrt3InterpolatingSubdividerLabsikGreinerT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/Sqrt3T.hh>

namespace {

using namespace of;
namespace U = OpenMesh::Subdivider::Uniform;

// One step at a time, so progress and cancel work between steps.
template <class Sub, class Mesh>
void run_steps(Sub& sub, Mesh& mesh, int steps, bool update_points, Progress& p) {
    sub.attach(mesh);
    for (int i = 0; i < steps; ++i) {
        p.check_cancel();
        p.report(double(i) / steps, "step " + std::to_string(i + 1) + " of " + std::to_string(steps));
        sub(1, update_points);
    }
    sub.detach();
}

double mean_edge_length(const TriMesh& m) {
    double sum = 0;
    for (auto eh : m.edges()) sum += m.calc_edge_length(eh);
    return m.n_edges() ? sum / double(m.n_edges()) : 0.0;
}

Value subdivide(FunctionCall& c) {
    const std::string fn = "subdivider.subdivide";
    const std::string algorithm = c.get_string("algorithm");
    int steps = int(c.get_int("steps"));
    bool update_points = c.get_bool("update_points");
    DataObject& o = c.get_object("obj");
    if (algorithm == "catmull_clark") {
        auto* obj = as_poly_mesh(&o);
        if (!obj) throw InvalidInput(fn + ": catmull_clark needs a PolyMesh, got a " + o.type_name());
        algo::modify(c, *obj, fn, UpdateType::Topology | UpdateType::Geometry, [&](PolyMeshObject& work) {
            U::CatmullClarkT<PolyMesh, double> sub;
            run_steps(sub, work.mesh(), steps, update_points, c.progress);
            algo::finish(work, true);
        });
        return ObjectRef{obj->id()};
    }
    auto& obj = algo::triangle_mesh_arg(c, fn);
    if (algorithm == "longest_edge" && c.has("max_edge_length") && c.get_double("max_edge_length") <= 0)
        throw InvalidInput(fn + ": max_edge_length must be positive");
    algo::modify(c, obj, fn, UpdateType::Topology | UpdateType::Geometry, [&](TriangleMeshObject& work) {
        TriMesh& mesh = work.mesh();
        if (algorithm == "loop") {
            U::LoopT<TriMesh, double> sub;
            run_steps(sub, mesh, steps, update_points, c.progress);
        } else if (algorithm == "sqrt3") {
            U::Sqrt3T<TriMesh, double> sub;
            run_steps(sub, mesh, steps, update_points, c.progress);
        } else if (algorithm == "interpolating_sqrt3") {
            U::InterpolatingSqrt3LGT<TriMesh, double> sub;
            run_steps(sub, mesh, steps, update_points, c.progress);
        } else if (algorithm == "modified_butterfly") {
            U::ModifiedButterflyT<TriMesh, double> sub;
            run_steps(sub, mesh, steps, update_points, c.progress);
        } else if (algorithm == "midpoint") {
            U::MidpointT<TriMesh, double> sub;
            run_steps(sub, mesh, steps, update_points, c.progress);
        } else if (algorithm == "longest_edge") {
            U::LongestEdgeT<TriMesh, double> sub;
            sub.set_max_edge_length(c.has("max_edge_length") ? c.get_double("max_edge_length") : 0.5 * mean_edge_length(mesh));
            run_steps(sub, mesh, steps, update_points, c.progress);
        } else {
            throw InvalidInput(fn + ": unknown algorithm '" + algorithm + "'");
        }
        algo::finish(work, true);
    });
    return ObjectRef{obj.id()};
}

void init(PluginContext& ctx) {
    ctx.info().description = "Uniform subdivision (OpenMesh Subdivider)";
    ctx.info().interfaces = {"Algorithm"};
    ctx.info().batch_ok = true;
    FunctionSpec f;
    f.plugin = "subdivider";
    f.name = "subdivide";
    f.doc = "Subdivides a mesh in place, `steps` times. Triangle meshes: loop, sqrt3, interpolating_sqrt3, "
            "modified_butterfly, longest_edge, midpoint; polygon meshes: catmull_clark. Returns the object. Undoable.";
    f.long_running = true;
    f.params = {
        required_param("obj", ValueType::Object, "mesh to subdivide"),
        param("algorithm", ValueType::String, "subdivision scheme", std::string("loop"))
            .one_of({"loop", "sqrt3", "interpolating_sqrt3", "modified_butterfly", "catmull_clark", "longest_edge",
                     "midpoint"}),
        param("steps", ValueType::Int, "number of subdivision steps", int64_t(1)).range(1, 10),
        param("update_points", ValueType::Bool, "move the old vertices (False: topological refinement only)", true),
        param("max_edge_length", ValueType::Double,
              "longest_edge only: split edges longer than this (default: half the mean edge length)"),
    };
    f.fn = subdivide;
    ctx.add_function(std::move(f));
}

}  // namespace

OF_PLUGIN(init)
