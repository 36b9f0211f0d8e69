// decimater: incremental decimation by edge collapses in order of quadric
// error (Garland & Heckbert 1997), with OpenMesh's decimater modules as
// constraints. Methods, each named for what runs: "heap" (HeapDecimaterT,
// DecimaterT's algorithm with optimal placement; the default: the most
// accurate in bench/bench_algorithms.py), "sweeps" (SweepDecimaterT,
// threshold sweeps: fastest), "openmesh" (OpenMesh's DecimaterT) and
// "openmesh_multiple_choice" (OpenMesh's McDecimaterT). Interfaces:
// Algorithm. Batch: yes.
#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/McDecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModAspectRatioT.hh>
#include <OpenMesh/Tools/Decimater/ModEdgeLengthT.hh>
#include <OpenMesh/Tools/Decimater/ModHausdorffT.hh>
#include <OpenMesh/Tools/Decimater/ModIndependentSetsT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalDeviationT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>
#include <OpenMesh/Tools/Decimater/ModRoundnessT.hh>
#include <OpenMesh/Tools/Decimater/Observer.hh>
#include <optional>
#include <type_traits>
#include <vector>

#include "heap_decimater.h"
#include "sweep_decimater.h"
#include "openflipper/core/plugin_api.h"
#include "openflipper/core/progress.h"
#include "openflipper/plugins/algorithm_common/mesh_algorithm.h"

namespace {

using namespace of;
namespace D = OpenMesh::Decimater;

// Forwards the decimater's notifications to the job and aborts on cancel.
class ProgressObserver : public D::Observer {
public:
    // offset: collapses of earlier rounds.
    ProgressObserver(Progress& p, size_t total, size_t offset)
        : D::Observer(std::max<size_t>(1, total / 100)), p_(p), total_(total), offset_(offset) {}
    void notify(size_t step) override { p_.report(std::min(1.0, double(offset_ + step) / double(total_)), "collapsing"); }
    bool abort() const override { return p_.cancel_requested(); }

private:
    Progress& p_;
    size_t total_, offset_;
};

enum class Method { Heap, Sweeps, OpenMesh, OpenMeshMultipleChoice };

Method method_of(FunctionCall& c) {
    const std::string& m = c.get_string("method");
    return m == "sweeps" ? Method::Sweeps : m == "openmesh" ? Method::OpenMesh
                         : m == "openmesh_multiple_choice" ? Method::OpenMeshMultipleChoice : Method::Heap;
}

// The modules that assume the remaining vertex stays where it is.
constexpr const char* kVertexPlacementModules[] = {"normal_deviation", "edge_length", "aspect_ratio", "roundness", "hausdorff"};

bool needs_vertex_placement(FunctionCall& c) {
    for (const char* p : kVertexPlacementModules)
        if (c.has(p)) return true;
    return c.get_bool("independent_sets");
}

// Whether the remaining vertex moves to its quadric's optimum. 'auto': where
// the method can (heap, sweeps) and no module asked for needs it to stay.
bool optimal_placement(FunctionCall& c) {
    const std::string& p = c.get_string("placement");
    if (p != "auto") return p == "optimal";
    const Method m = method_of(c);
    return (m == Method::Heap || m == Method::Sweeps) && !needs_vertex_placement(c);
}

// The quadric module (priority) plus the optional binary modules asked for.
template <class Dec>
void add_modules(Dec& dec, FunctionCall& c) {
    if constexpr (std::is_same_v<Dec, decimation::HeapDecimaterT<TriMesh>> ||
                  std::is_same_v<Dec, decimation::SweepDecimaterT<TriMesh>>) {
        // Optimal placement: our quadric module, which places v1, and the
        // engine's flip test over both one-rings; no other module (checked).
        if (optimal_placement(c)) {
            decimation::ModQuadricPlacementT<TriMesh>::Handle hq;
            dec.add(hq);
            if (c.has("max_error")) dec.module(hq).set_max_err(c.get_double("max_error") * c.get_double("max_error"));
            // Sweeps: plain plane quadrics plus boundary planes (area weights
            // let the finely tessellated parts of a mesh collapse further:
            // a larger Hausdorff distance in bench_algorithms).
            if constexpr (std::is_same_v<Dec, decimation::SweepDecimaterT<TriMesh>>)
                dec.module(hq).set_area_weighted(false);
            dec.set_placement(&dec.module(hq), c.get_bool("prevent_flips"));
            return;
        }
    }
    D::ModQuadricT<TriMesh>::Handle hq;
    dec.add(hq);
    // The quadric is a sum of squared distances: bound it by max_error^2.
    if (c.has("max_error")) dec.module(hq).set_max_err(c.get_double("max_error") * c.get_double("max_error"), true);
    else dec.module(hq).unset_max_err();
    if (c.get_bool("prevent_flips")) {
        D::ModNormalFlippingT<TriMesh>::Handle h;
        dec.add(h);
    }
    if (c.has("normal_deviation")) {
        D::ModNormalDeviationT<TriMesh>::Handle h;
        dec.add(h);
        dec.module(h).set_normal_deviation(c.get_double("normal_deviation"));
    }
    if (c.has("edge_length")) {
        D::ModEdgeLengthT<TriMesh>::Handle h;
        dec.add(h);
        dec.module(h).set_edge_length(c.get_double("edge_length"));
        dec.module(h).set_binary(true);
    }
    if (c.has("aspect_ratio")) {
        D::ModAspectRatioT<TriMesh>::Handle h;
        dec.add(h);
        dec.module(h).set_aspect_ratio(c.get_double("aspect_ratio"));
        dec.module(h).set_binary(true);
    }
    if (c.has("roundness")) {
        D::ModRoundnessT<TriMesh>::Handle h;
        dec.add(h);
        dec.module(h).set_min_angle(c.get_double("roundness"), true);
    }
    if (c.has("hausdorff")) {
        D::ModHausdorffT<TriMesh>::Handle h;
        dec.add(h);
        dec.module(h).set_tolerance(c.get_double("hausdorff"));
    }
    if (c.get_bool("independent_sets")) {
        D::ModIndependentSetsT<TriMesh>::Handle h;
        dec.add(h);
    }
}

Value decimate(FunctionCall& c) {
    const std::string fn = "decimater.decimate";
    auto& obj = algo::triangle_mesh_arg(c, fn);
    const auto& m0 = obj.mesh();
    bool by_vertices = c.has("vertices"), by_faces = c.has("faces"), by_error = c.has("max_error");
    if (!by_vertices && !by_faces && !by_error)
        throw InvalidInput(fn + ": give at least one target: vertices, faces or max_error");
    if (by_vertices && size_t(c.get_int("vertices")) > m0.n_vertices())
        throw InvalidInput(fn + ": target vertices=" + std::to_string(c.get_int("vertices")) + " is above the current count " +
                           std::to_string(m0.n_vertices()));
    if (by_faces && size_t(c.get_int("faces")) > m0.n_faces())
        throw InvalidInput(fn + ": target faces=" + std::to_string(c.get_int("faces")) + " is above the current count " +
                           std::to_string(m0.n_faces()));
    const Method method = method_of(c);
    const bool optimal = optimal_placement(c);
    if (method == Method::Sweeps && !optimal)
        throw InvalidInput(fn + ": method='sweeps' places vertices optimally: placement='vertex' and the modules "
                                "normal_deviation, edge_length, aspect_ratio, roundness, hausdorff and independent_sets "
                                "need method='heap' (or 'openmesh')");
    if (optimal) {
        if (method != Method::Heap && method != Method::Sweeps)
            throw InvalidInput(fn + ": placement='optimal' needs method='heap' or 'sweeps', got method='" +
                               c.get_string("method") + "'");
        for (const char* p : kVertexPlacementModules)
            if (c.has(p))
                throw InvalidInput(fn + ": placement='optimal' cannot be combined with " + p +
                                   " (its module assumes the remaining vertex stays put; use placement='vertex')");
        if (c.get_bool("independent_sets"))
            throw InvalidInput(fn + ": placement='optimal' cannot be combined with independent_sets (use placement='vertex')");
    }
    bool lock = c.get_bool("lock_selected");
    if (lock && algo::selected_vertex_count(obj) == 0)
        throw InvalidInput(fn + ": lock_selected=True but no vertex is selected");
    if (lock && c.get_bool("selection_only"))
        throw InvalidInput(fn + ": lock_selected and selection_only exclude each other (one keeps the selection, the "
                                "other decimates only it)");
    std::optional<algo::SelectedRegion> region;
    if (c.get_bool("selection_only")) region = algo::selected_region(obj, fn);

    ValueDict out;
    algo::modify(c, obj, fn, UpdateType::Topology | UpdateType::Geometry, [&](TriangleMeshObject& work) {
        TriMesh& mesh = work.mesh();
        // Vertices the user locks (lock_selected, or all but the region's
        // with selection_only), kept apart from the locks ModIndependentSets
        // sets around every collapse. A locked vertex is never removed and
        // never moved.
        OpenMesh::VPropHandleT<uint8_t> user_locked;
        mesh.add_property(user_locked);
        for (auto vh : mesh.vertices())
            mesh.property(user_locked, vh) = mesh.status(vh).locked() || (lock && mesh.property(work.vertex_selection(), vh)) ||
                                             (region && !region->vertices[size_t(vh.idx())]);

        const size_t nv = mesh.n_vertices(), nf = mesh.n_faces();
        const size_t tv = by_vertices ? size_t(c.get_int("vertices")) : 0;
        const size_t tf = by_faces ? size_t(c.get_int("faces")) : 0;
        const size_t expected = nv - std::min(nv, std::max(tv, by_faces ? (nv * tf) / std::max<size_t>(nf, 1) : 0));
        const bool independent = c.get_bool("independent_sets");
        const bool multiple_choice = method == Method::OpenMeshMultipleChoice;
        c.progress.report(0.0, "collapsing");
        size_t collapses = 0;
        // A round decimates until the target is met or no collapse is legal.
        // With independent sets a round collapses one independent set, so
        // rounds repeat, the module's locks lifted, until the target is met.
        while (true) {
            for (auto vh : mesh.vertices()) mesh.status(vh).set_locked(mesh.property(user_locked, vh));
            if (method != Method::Sweeps) mesh.update_face_normals();  // the flip tests read them (the sweeps' does not)
            ProgressObserver observer(c.progress, std::max<size_t>(expected, 1), collapses);
            auto run = [&](auto& dec) -> size_t {
                add_modules(dec, c);
                if (!dec.initialize()) throw InvalidInput(fn + ": the decimater could not be initialized");
                dec.set_observer(&observer);
                size_t n = 0;
                if (by_faces) n = dec.decimate_to_faces(tv, tf);
                else if (by_vertices) n = dec.decimate_to(tv);
                else n = dec.decimate(0);
                dec.set_observer(nullptr);
                return n;
            };
            size_t done = 0;
            switch (method) {
                case Method::OpenMeshMultipleChoice: {
                    D::McDecimaterT<TriMesh> dec(mesh);
                    dec.set_samples(size_t(c.get_int("samples")));
                    done = run(dec);
                    break;
                }
                case Method::Sweeps: {
                    decimation::SweepDecimaterT<TriMesh> dec(mesh);
                    done = run(dec);
                    break;
                }
                case Method::OpenMesh: {
                    D::DecimaterT<TriMesh> dec(mesh);
                    done = run(dec);
                    break;
                }
                case Method::Heap: {
                    decimation::HeapDecimaterT<TriMesh> dec(mesh);
                    done = run(dec);
                    break;
                }
            }
            c.progress.check_cancel();
            mesh.garbage_collection();
            collapses += done;
            const bool reached = (by_vertices && mesh.n_vertices() <= tv) || (by_faces && mesh.n_faces() <= tf);
            // Multiple choice also stops when a round of random samples finds no
            // legal collapse, the sweeps when edges wait for a neighbour's
            // collapse: go on while rounds make progress.
            if ((!independent && !multiple_choice && method != Method::Sweeps) || done == 0 || reached) break;
        }
        for (auto vh : mesh.vertices()) mesh.status(vh).set_locked(false);
        mesh.remove_property(user_locked);
        algo::finish(work, true);
        out["vertices"] = int64_t(mesh.n_vertices());
        out["faces"] = int64_t(mesh.n_faces());
        out["collapses"] = int64_t(collapses);
    });
    return out;
}

void init(PluginContext& ctx) {
    ctx.info().description = "Mesh decimation by quadric error (heap or threshold sweeps; OpenMesh's decimaters and modules)";
    ctx.info().interfaces = {"Algorithm"};
    ctx.info().batch_ok = true;
    FunctionSpec f;
    f.plugin = "decimater";
    f.name = "decimate";
    f.doc = "Collapses halfedges in order of quadric error until a target is met: vertices, faces and/or max_error "
            "(at least one). Optional binary modules constrain which collapses are legal. Returns a dict with the new "
            "'vertices' and 'faces' counts and the number of 'collapses'. Undoable.";
    f.long_running = true;
    f.params = {
        required_param("obj", ValueType::Object, "triangle mesh to decimate").of_type("TriangleMesh"),
        param("vertices", ValueType::Int, "target vertex count (at most the current count)").at_least(0),
        param("faces", ValueType::Int, "target face count (at most the current count)").at_least(0),
        param("max_error", ValueType::Double, "largest quadric error allowed, as a distance (its square bounds the quadric)")
            .at_least(0),
        param("normal_deviation", ValueType::Double, "largest normal change of a face in degrees (ModNormalDeviation)")
            .range(0, 180),
        param("edge_length", ValueType::Double, "collapse only edges shorter than this (ModEdgeLength)")
            .at_least(0),
        param("aspect_ratio", ValueType::Double, "smallest allowed triangle aspect ratio (ModAspectRatio)").at_least(1),
        param("roundness", ValueType::Double, "smallest allowed triangle angle in degrees (ModRoundness)").range(0, 60),
        param("hausdorff", ValueType::Double,
              "largest distance of any input vertex from the result (ModHausdorff; measured at the input's "
              "vertices, so the sampled surface distance may be somewhat larger)")
            .at_least(0),
        param("independent_sets", ValueType::Bool,
              "collapse in rounds of independent sets (ModIndependentSets: no two collapses of a round touch)", false),
        param("method", ValueType::String,
              "'heap' (default, the most accurate): always the cheapest collapse next, a heap of vertices keyed by "
              "their cheapest legal collapse (OpenMesh DecimaterT's algorithm in our engine, which can also move the "
              "remaining vertex); 'sweeps': quadric-optimal edge collapses in threshold sweeps over the edges "
              "(Forstmann's order, as fast-simplification; fastest, slightly larger error, optimal placement only); "
              "'openmesh': OpenMesh's DecimaterT itself (the same collapses as 'heap' with placement='vertex'); "
              "'openmesh_multiple_choice': OpenMesh's McDecimaterT, the cheapest of `samples` random collapses "
              "(Wu & Kobbelt 2002; larger error)",
              std::string("heap"))
            .one_of({"heap", "sweeps", "openmesh", "openmesh_multiple_choice"}),
        param("placement", ValueType::String,
              "'optimal': the remaining vertex moves to the point of least quadric error (Garland & Heckbert; "
              "method 'heap' or 'sweeps', with max_error, prevent_flips, lock_selected and selection_only but no "
              "other module; boundary, locked and feature vertices stay put); 'vertex': it stays where it is "
              "(halfedge collapse, as OpenMesh's DecimaterT); 'auto': optimal where the method and modules allow it",
              std::string("auto"))
            .one_of({"auto", "optimal", "vertex"}),
        param("samples", ValueType::Int, "openmesh_multiple_choice: random candidates per collapse", int64_t(8)).range(1, 1000),
        param("prevent_flips", ValueType::Bool, "forbid collapses that flip a face normal (ModNormalFlipping)", true),
        param("lock_selected", ValueType::Bool, "keep the selected vertices (needs a vertex selection)", false),
        param("selection_only", ValueType::Bool,
              "decimate only the selected region: remove and move only the selected vertices, or with a face "
              "selection the vertices all of whose faces are selected (the targets still count the whole mesh)",
              false),
    };
    f.fn = decimate;
    ctx.add_function(std::move(f));
}

}  // namespace

OF_PLUGIN(init)
