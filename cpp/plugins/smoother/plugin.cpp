// smoother: Jacobi-Laplace smoothing (tangential, normal or both; C0/C1/C2
// continuity), optionally restricted to the vertex selection and keeping
// feature vertices and edges fixed. C0/C1: OpenMesh's JacobiLaplaceSmootherT
// or our parallel, bit-identical copy of it (jacobi_laplace.h); C2: ours.
// Interfaces: Algorithm. Batch: yes.

#include "openflipper/core/plugin_api.h"
#include "openflipper/core/progress.h"
#include "openflipper/plugins/algorithm_common/mesh_algorithm.h"
#include "openflipper/plugins/smoother/jacobi_laplace.h"
#include "openflipper/plugins/smoother/tri_laplace.h"
#include "openflipper/types/parallel_chunks.h"

#include <OpenMesh/Tools/Smoother/JacobiLaplaceSmootherT.hh>

#include <algorithm>
#include <chrono>
#include <optional>

namespace {

using namespace of;
using Smoother = OpenMesh::Smoother::JacobiLaplaceSmootherT<TriMesh>;

// Status selected/feature flags from the region's vertices and the object's
// feature masks (none, all false: cleared), in parallel.
void set_status_flags(TriangleMeshObject& work, const std::vector<uint8_t>* movable, bool features) {
    TriMesh& mesh = work.mesh();
    detail::parallel_chunks(mesh.n_vertices(), 1 << 14, 4, [&](size_t, size_t b, size_t e) {
        for (size_t i = b; i < e; ++i) {
            const TriMesh::VertexHandle vh{int(i)};
            auto& st = mesh.status(vh);
            if (st.deleted()) continue;
            st.set_selected(movable && (*movable)[i]);
            st.set_feature(features && mesh.property(work.vertex_feature(), vh));
        }
    });
    detail::parallel_chunks(mesh.n_edges(), 1 << 14, 4, [&](size_t, size_t b, size_t e) {
        for (size_t i = b; i < e; ++i) {
            const TriMesh::EdgeHandle eh{int(i)};
            if (!mesh.status(eh).deleted()) mesh.status(eh).set_feature(features && mesh.property(work.edge_feature(), eh));
        }
    });
}

Value smooth(FunctionCall& c) {
    const std::string fn = "smoother.smooth";
    auto& obj = algo::triangle_mesh_arg(c, fn);
    int iterations = int(c.get_int("iterations"));
    const std::string comp = c.get_string("component"), cont = c.get_string("continuity");
    const bool use_openmesh = c.get_string("method") == "openmesh";
    const bool keep_features = c.get_bool("preserve_features");
    std::optional<algo::SelectedRegion> region;
    if (c.get_bool("selection_only")) {
        region = algo::selected_region(obj, fn);
        // None movable would mean all to OpenMesh's smoother (no vertex selected).
        if (std::find(region->vertices.begin(), region->vertices.end(), 1) == region->vertices.end())
            throw InvalidInput(fn + ": selection_only=True but no vertex has all its faces selected (with a face selection "
                                    "the vertices inside it move; select more faces)");
    }
    const auto om_component = comp == "tangential" ? Smoother::Tangential
                                : comp == "normal"   ? Smoother::Normal
                                                     : Smoother::Tangential_and_Normal;
    auto continuity = cont == "C0" ? Smoother::C0 : cont == "C1" ? Smoother::C1 : Smoother::C2;
    const auto component = comp == "tangential" ? smooth::Component::Tangential
                           : comp == "normal"   ? smooth::Component::Normal
                                                : smooth::Component::Both;
    const double tolerance = c.has("max_distance") ? c.get_double("max_distance") : -1.0;

    algo::modify(c, obj, fn, UpdateType::Geometry, [&](TriangleMeshObject& work) {
        TriMesh& mesh = work.mesh();
        // The smoothers read OpenMesh status flags; set them from our masks on the copy only.
        set_status_flags(work, region ? &region->vertices : nullptr, keep_features);
        if (continuity == Smoother::C2) {
            // OpenMesh's smoother has no C2 step (see tri_laplace.h): ours.
            smooth::TriLaplace smoother(mesh, component, keep_features);
            for (int i = 0; i < iterations; ++i) {
                c.progress.check_cancel();
                c.progress.report(double(i) / iterations, "smoothing");
                smoother.step();
            }
        } else if (!use_openmesh) {
            smooth::JacobiLaplace smoother(mesh, component, continuity == Smoother::C1, keep_features, tolerance);
            smoother.smooth(unsigned(iterations), [&](unsigned i) {
                c.progress.check_cancel();
                c.progress.report(double(i) / iterations, "smoothing");
            });
        } else {
            Smoother smoother(mesh);
            smoother.skip_features(keep_features);
            smoother.initialize(om_component, continuity);
            if (tolerance >= 0) smoother.set_absolute_local_error(tolerance);
            // Each smooth(n) call first scans every vertex for the active ones; run
            // the iterations in batches of ~0.2 s (sized by the first) so that scan
            // is paid a few times, not once per iteration, and cancel still answers.
            int done = 0, batch = 1;
            while (done < iterations) {
                c.progress.check_cancel();
                c.progress.report(double(done) / iterations, "smoothing");
                const int n = std::min(batch, iterations - done);
                const auto t0 = std::chrono::steady_clock::now();
                smoother.smooth(unsigned(n));
                if (done == 0) {
                    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                    batch = int(std::clamp(0.2 / std::max(s, 1e-6), 1.0, double(iterations)));
                }
                done += n;
            }
        }
        set_status_flags(work, nullptr, false);
        algo::finish(work, false);
    });
    return ObjectRef{obj.id()};
}

void init(PluginContext& ctx) {
    ctx.info().description = "Laplacian smoothing (OpenMesh's Jacobi-Laplace smoother, in parallel)";
    ctx.info().interfaces = {"Algorithm"};
    ctx.info().batch_ok = true;
    FunctionSpec f;
    f.plugin = "smoother";
    f.name = "smooth";
    f.doc = "Moves vertices towards the (umbrella) Laplacian of their neighbours, `iterations` times, in the tangent "
            "plane, along the normal (OpenMesh's cotangent weights, whose Laplacian points along it; not projected) or "
            "both; C1/C2 use the squared/cubed Laplacian (C2: our own step, OpenMesh's "
            "smoother has none). Boundary vertices stay (C1/C2: also the rings next to the boundary). "
            "Returns the object. Undoable.";
    f.long_running = true;
    f.params = {
        required_param("obj", ValueType::Object, "triangle mesh to smooth").of_type("TriangleMesh"),
        param("iterations", ValueType::Int, "number of smoothing iterations", int64_t(10)).range(0, 100000),
        param("component", ValueType::String, "which displacement component to apply", std::string("tangential_normal"))
            .one_of({"tangential", "normal", "tangential_normal"}),
        param("continuity", ValueType::String, "C0: Laplacian, C1: bi-Laplacian, C2: tri-Laplacian", std::string("C0"))
            .one_of({"C0", "C1", "C2"}),
        param("selection_only", ValueType::Bool,
              "move only the selected region: the selected vertices, or with a face selection the vertices all of "
              "whose faces are selected",
              false),
        param("preserve_features", ValueType::Bool, "keep feature vertices and edges fixed", false),
        param("max_distance", ValueType::Double,
              "C0/C1, normal or both components: largest distance a vertex may move along its normal "
              "from where it started (OpenMesh's local error check)")
            .at_least(0),
        param("method", ValueType::String,
              "C0/C1: 'parallel' (ours, multi-threaded) or 'openmesh' (OpenMesh's JacobiLaplaceSmootherT, one "
              "thread); both give the same points bit for bit. C2 always uses ours",
              std::string("parallel"))
            .one_of({"parallel", "openmesh"}),
    };
    f.fn = smooth;
    ctx.add_function(std::move(f));
}

}  // namespace

OF_PLUGIN(init)
