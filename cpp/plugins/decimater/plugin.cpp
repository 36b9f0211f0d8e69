// decimater: incremental decimation by halfedge collapses with OpenMesh's
// Decimater (quadric error priority, Garland & Heckbert 1997) plus optional
// binary modules. Interfaces: Algorithm. Batch: yes.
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
#include <type_traits>
#include <vector>

#include "edge_decimater.h"
#include "fast_decimater.h"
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

// 'auto' resolved: 'optimal' for method='fast', 'vertex' otherwise.
std::string placement(FunctionCall& c) {
    const std::string p = c.get_string("placement");
    return p != "auto" ? p : c.get_string("method") == "fast" ? "optimal" : "vertex";
}

// The quadric module (priority) plus the optional binary modules asked for.
template <class Dec>
void add_modules(Dec& dec, FunctionCall& c) {
    if constexpr (std::is_same_v<Dec, decimation::FastDecimaterT<TriMesh>> ||
                  std::is_same_v<Dec, decimation::EdgeDecimaterT<TriMesh>>) {
        // Optimal placement: our quadric module, which places v1, and the
        // engine's flip test over both one-rings; no other module (checked).
        if (placement(c) == "optimal") {
            decimation::ModQuadricPlacementT<TriMesh>::Handle hq;
            dec.add(hq);
            if (c.has("max_error")) dec.module(hq).set_max_err(c.get_double("max_error") * c.get_double("max_error"));
            // 'fast': plain plane quadrics plus boundary planes (area weights
            // let the fine parts of a mesh collapse further: Hausdorff 1.76e-4
            // against 1.61e-4 on bench_algorithms' igea).
            if constexpr (std::is_same_v<Dec, decimation::EdgeDecimaterT<TriMesh>>)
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
    const bool optimal = placement(c) == "optimal";
    if (c.get_string("method") == "fast" && !optimal)
        throw InvalidInput(fn + ": method='fast' places vertices optimally; placement='vertex' needs method='heap'");
    if (optimal) {
        if (c.get_string("method") != "heap" && c.get_string("method") != "fast")
            throw InvalidInput(fn + ": placement='optimal' needs method='heap' or 'fast', got method='" +
                               c.get_string("method") + "'");
        for (const char* p : {"normal_deviation", "edge_length", "aspect_ratio", "roundness", "hausdorff"})
            if (c.has(p))
                throw InvalidInput(fn + ": placement='optimal' cannot be combined with " + p +
                                   " (its module assumes the remaining vertex stays put)");
        if (c.get_bool("independent_sets"))
            throw InvalidInput(fn + ": placement='optimal' cannot be combined with independent_sets");
    }
    bool lock = c.get_bool("lock_selected");
    if (lock && algo::selected_vertex_count(obj) == 0)
        throw InvalidInput(fn + ": lock_selected=True but no vertex is selected");

    ValueDict out;
    algo::modify(c, obj, fn, UpdateType::Topology | UpdateType::Geometry, [&](TriangleMeshObject& work) {
        TriMesh& mesh = work.mesh();
        // Vertices the user locks (lock_selected), kept apart from the locks
        // ModIndependentSets sets around every collapse.
        OpenMesh::VPropHandleT<uint8_t> user_locked;
        mesh.add_property(user_locked);
        for (auto vh : mesh.vertices())
            mesh.property(user_locked, vh) = mesh.status(vh).locked() || (lock && mesh.property(work.vertex_selection(), vh));

        const size_t nv = mesh.n_vertices(), nf = mesh.n_faces();
        const size_t tv = by_vertices ? size_t(c.get_int("vertices")) : 0;
        const size_t tf = by_faces ? size_t(c.get_int("faces")) : 0;
        const size_t expected = nv - std::min(nv, std::max(tv, by_faces ? (nv * tf) / std::max<size_t>(nf, 1) : 0));
        const bool independent = c.get_bool("independent_sets");
        const std::string method = c.get_string("method");
        const bool multiple_choice = method == "multiple_choice";
        c.progress.report(0.0, "collapsing");
        size_t collapses = 0;
        // A round decimates until the target is met or no collapse is legal.
        // With independent sets a round collapses one independent set, so
        // rounds repeat, the module's locks lifted, until the target is met.
        while (true) {
            for (auto vh : mesh.vertices()) mesh.status(vh).set_locked(mesh.property(user_locked, vh));
            if (method != "fast") mesh.update_face_normals();  // the flip tests read them ('fast' does not)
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
            if (multiple_choice) {
                D::McDecimaterT<TriMesh> dec(mesh);
                dec.set_samples(size_t(c.get_int("samples")));
                done = run(dec);
            } else if (method == "fast") {
                decimation::EdgeDecimaterT<TriMesh> dec(mesh);
                done = run(dec);
            } else if (method == "heap_openmesh") {
                D::DecimaterT<TriMesh> dec(mesh);
                done = run(dec);
            } else {
                decimation::FastDecimaterT<TriMesh> dec(mesh);
                done = run(dec);
            }
            c.progress.check_cancel();
            mesh.garbage_collection();
            collapses += done;
            const bool reached = (by_vertices && mesh.n_vertices() <= tv) || (by_faces && mesh.n_faces() <= tf);
            // Multiple choice also stops when a round of random samples finds no
            // legal collapse, fast when its heap runs dry while edges wait
            // for a neighbour's collapse: go on while rounds make progress.
            if ((!independent && !multiple_choice && method != "fast") || done == 0 || reached) break;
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
    ctx.info().description = "Mesh decimation (OpenMesh Decimater: quadric error + optional modules)";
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
              "'heap': always the cheapest collapse next (DecimaterT's algorithm on OpenMesh's BaseDecimaterT with "
              "the legality test inlined, several times faster); 'heap_openmesh': the same collapses by OpenMesh's "
              "DecimaterT itself; 'fast': quadric-optimal edge collapses (Garland & Heckbert, plain plane quadrics) in "
              "threshold sweeps over the edges (Forstmann's order, as fast-simplification; fastest, optimal placement "
              "only, same restrictions); 'multiple_choice': the cheapest "
              "of `samples` random ones (McDecimaterT, Wu & Kobbelt 2002; larger error)",
              std::string("heap"))
            .one_of({"heap", "heap_openmesh", "fast", "multiple_choice"}),
        param("placement", ValueType::String,
              "'vertex': the remaining vertex stays where it is (halfedge collapse, as OpenMesh's DecimaterT); "
              "'optimal': it moves to the point of least quadric error (Garland & Heckbert; smaller error; "
              "method='heap' or 'fast', with max_error, prevent_flips and lock_selected but no other module; "
              "boundary, locked and feature vertices stay put); 'auto': optimal for method='fast', vertex otherwise",
              std::string("auto"))
            .one_of({"auto", "vertex", "optimal"}),
        param("samples", ValueType::Int, "multiple_choice: random candidates per collapse", int64_t(8)).range(1, 1000),
        param("prevent_flips", ValueType::Bool, "forbid collapses that flip a face normal (ModNormalFlipping)", true),
        param("lock_selected", ValueType::Bool, "keep the selected vertices (needs a vertex selection)", false),
    };
    f.fn = decimate;
    ctx.add_function(std::move(f));
}

}  // namespace

OF_PLUGIN(init)
