// subdivider: uniform subdivision with OpenMesh's Subdivider: Loop (1987),
// sqrt3 (Kobbelt 2000), interpolating sqrt3 (Labsik & Greiner 2000),
// modified butterfly (Zorin et al. 1996), Catmull-Clark (poly meshes),
// longest-edge splitting and midpoint; Loop, midpoint and longest-edge also
// on the selected region only (region_subdivision.h, remesh_ops.h).
// Interfaces: Algorithm. Batch: yes.

#include "openflipper/core/memory_budget.h"
#include "openflipper/core/plugin_api.h"
#include "openflipper/core/progress.h"
#include "openflipper/plugins/algorithm_common/mesh_algorithm.h"
#include "openflipper/plugins/algorithm_common/remesh_ops.h"
#include "openflipper/plugins/subdivider/region_subdivision.h"

#include <OpenMesh/Tools/Subdivider/Uniform/CatmullClarkT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/LongestEdgeT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/LoopT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/MidpointT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/ModifiedButterFlyT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/Sqrt3InterpolatingSubdividerLabsikGreinerT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/Sqrt3T.hh>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

namespace {

using namespace of;
namespace U = OpenMesh::Subdivider::Uniform;

// One step at a time, so progress and cancel work between steps.
// Detached on every way out (cancel, bad_alloc...): OpenMesh's base
// destructor detaches too, but by then the scheme's cleanup is pure virtual.
template <class Sub, class Mesh>
void run_steps(Sub& sub, Mesh& mesh, int steps, bool update_points, Progress& p) {
    struct Attached {
        Sub& sub;
        ~Attached() { sub.detach(); }
    };
    sub.attach(mesh);
    const Attached attached{sub};
    for (int i = 0; i < steps; ++i) {
        p.check_cancel();
        p.report(double(i) / steps, "step " + std::to_string(i + 1) + " of " + std::to_string(steps));
        sub(1, update_points);
    }
}

// Bytes a face of the result takes with its share of vertices, edges and
// halfedges, their properties and the scheme's scratch (bench_algorithms.py
// measures it: about 170 for Loop on the bunny).
constexpr double kBytesPerFace = 200;

// The faces `steps` steps of algorithm make of `faces` faces with `corners`
// corners in all (Catmull-Clark's first step makes a quad per corner;
// longest_edge: at most what midpoint makes).
double faces_after(const std::string& algorithm, int steps, double faces, double corners) {
    const double growth = algorithm == "sqrt3" || algorithm == "interpolating_sqrt3" ? 3 : 4;
    if (algorithm == "catmull_clark") return corners * std::pow(growth, steps - 1);
    return faces * std::pow(growth, steps);
}

void require_memory_for(const std::string& fn, const std::string& algorithm, int steps, double faces, double corners) {
    const double result = faces_after(algorithm, steps, faces, corners);
    char faces_text[32];
    std::snprintf(faces_text, sizeof faces_text, "%.3g", result);
    require_memory(result * kBytesPerFace, fn + "(algorithm='" + algorithm + "', steps=" + std::to_string(steps) +
                                              "), making about " + faces_text + " faces,");
}

double mean_edge_length(const TriMesh& m) {
    double sum = 0;
    for (auto eh : m.edges()) sum += m.calc_edge_length(eh);
    return m.n_edges() ? sum / double(m.n_edges()) : 0.0;
}

// selection_only: `steps` steps on the selected region (algo::selected_region).
void subdivide_selected(TriangleMeshObject& work, const algo::SelectedRegion& region, const std::string& algorithm, int steps,
                        bool update_points, double max_edge_length, Progress& progress) {
    TriMesh& mesh = work.mesh();
    OpenMesh::FPropHandleT<uint8_t> in;
    mesh.add_property(in);
    for (auto f : mesh.faces()) mesh.property(in, f) = region.faces[size_t(f.idx())];
    for (int i = 0; i < steps; ++i) {
        progress.check_cancel();
        progress.report(double(i) / steps, "step " + std::to_string(i + 1) + " of " + std::to_string(steps));
        if (algorithm == "longest_edge") {
            algo::Region r{mesh, in, OpenMesh::EPropHandleT<uint8_t>()};
            algo::split_long_edges(r, max_edge_length, &progress);
        } else {
            subdivision::subdivide_region(mesh, in,
                                          algorithm == "loop" ? subdivision::RegionScheme::Loop : subdivision::RegionScheme::Midpoint,
                                          update_points);
            mesh.garbage_collection();
        }
    }
    mesh.remove_property(in);
}

Value subdivide(FunctionCall& c) {
    const std::string fn = "subdivider.subdivide";
    const std::string algorithm = c.get_string("algorithm");
    int steps = int(c.get_int("steps"));
    bool update_points = c.get_bool("update_points");
    const bool selection_only = c.get_bool("selection_only");
    DataObject& o = c.get_object("obj");
    if (selection_only && algorithm != "loop" && algorithm != "midpoint" && algorithm != "longest_edge")
        throw InvalidInput(fn + ": selection_only=True works with algorithm loop, midpoint or longest_edge, not '" + algorithm + "'");
    if (algorithm == "catmull_clark") {
        auto* obj = as_poly_mesh(&o);
        if (!obj) throw InvalidInput(fn + ": catmull_clark needs a PolyMesh, got a " + o.type_name());
        require_memory_for(fn, algorithm, steps, double(obj->mesh().n_faces()), double(obj->mesh().n_halfedges()));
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
    std::optional<algo::SelectedRegion> region;
    if (selection_only) region = algo::selected_region(obj, fn);
    const double faces = region ? double(std::count(region->faces.begin(), region->faces.end(), 1)) : double(obj.mesh().n_faces());
    require_memory_for(fn, algorithm, steps, faces, 3 * faces);
    algo::modify(c, obj, fn, UpdateType::Topology | UpdateType::Geometry, [&](TriangleMeshObject& work) {
        TriMesh& mesh = work.mesh();
        const double max_edge = c.has("max_edge_length") ? c.get_double("max_edge_length") : 0.5 * mean_edge_length(mesh);
        if (region) {
            subdivide_selected(work, *region, algorithm, steps, update_points, max_edge, c.progress);
        } else if (algorithm == "loop") {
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
            sub.set_max_edge_length(max_edge);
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
        param("selection_only", ValueType::Bool,
              "subdivide only the selected region (loop, midpoint, longest_edge): the selected faces, or the faces whose "
              "vertices are all selected; only edges inside it are split, so the other faces stay as they are and "
              "the region's border faces are split in 2 or 3 to fit",
              false),
    };
    f.fn = subdivide;
    ctx.add_function(std::move(f));
}

}  // namespace

OF_PLUGIN(init)
