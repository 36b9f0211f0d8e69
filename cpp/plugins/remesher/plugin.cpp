// remesher: isotropic remeshing to a target edge length (split, collapse,
// flip, tangential relaxation, projection back to the input), on the whole
// mesh or the selection only. Interfaces: Algorithm. Batch: yes.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "openflipper/core/memory_budget.h"
#include "openflipper/core/plugin_api.h"
#include "openflipper/plugins/algorithm_common/mesh_algorithm.h"
#include "openflipper/plugins/remesher/isotropic.h"

namespace {

using namespace of;

constexpr double kMaxFaces = 5e7;  // refuse targets that would make more faces than this
// Bytes per face of the result while remeshing (the mesh, its properties and the work copy's scratch).
constexpr double kBytesPerFace = 250;

double mean_edge_length(const TriMesh& m) {
    double sum = 0;
    for (auto e : m.edges()) sum += m.calc_edge_length(e);
    return m.n_edges() ? sum / double(m.n_edges()) : 0.0;
}

double area(const TriMesh& m) {
    double a = 0;
    for (auto f : m.faces()) a += m.calc_face_area(f);
    return a;
}

Value isotropic(FunctionCall& c) {
    const std::string fn = "remesher.isotropic";
    auto& obj = algo::triangle_mesh_arg(c, fn);
    const TriMesh& m0 = obj.mesh();
    if (m0.n_faces() == 0) throw InvalidInput(fn + ": the mesh has no faces");
    remesh::Options opt;
    opt.edge_length = c.has("edge_length") ? c.get_double("edge_length") : mean_edge_length(m0);
    opt.iterations = int(c.get_int("iterations"));
    opt.project = c.get_bool("project");
    if (!(opt.edge_length > 0)) throw InvalidInput(fn + ": edge_length must be positive");
    // An equilateral triangle of side L has area sqrt(3)/4 L^2.
    const double expected = area(m0) / (std::sqrt(3.0) / 4 * opt.edge_length * opt.edge_length);
    if (expected > kMaxFaces)
        throw InvalidInput(fn + ": edge_length=" + std::to_string(opt.edge_length) + " would make about " +
                           std::to_string(size_t(expected)) + " faces (limit " + std::to_string(size_t(kMaxFaces)) + ")");
    require_memory(std::max(expected, double(m0.n_faces())) * kBytesPerFace,
                   fn + "(edge_length=" + std::to_string(opt.edge_length) + "), making about " +
                       std::to_string(size_t(expected)) + " faces,");
    const bool selection_only = c.get_bool("selection_only"), preserve = c.get_bool("preserve_features");
    const bool by_angle = c.has("feature_angle");
    const double sharp = by_angle ? c.get_double("feature_angle") * std::numbers::pi / 180 : 0.0;
    std::optional<algo::SelectedRegion> region;
    if (selection_only) region = algo::selected_region(obj, fn);

    ValueDict out;
    algo::modify(c, obj, fn, UpdateType::Topology | UpdateType::Geometry | UpdateType::Selection, [&](TriangleMeshObject& work) {
        TriMesh& mesh = work.mesh();
        OpenMesh::FPropHandleT<uint8_t> in;
        mesh.add_property(in);
        for (auto f : mesh.faces()) mesh.property(in, f) = !region || region->faces[size_t(f.idx())];
        // Features to keep: the object's tags and/or edges sharper than feature_angle.
        OpenMesh::EPropHandleT<uint8_t> feature;
        if (preserve || by_angle) {
            mesh.add_property(feature);
            mesh.update_face_normals();
            for (auto e : mesh.edges())
                mesh.property(feature, e) = (preserve && mesh.property(work.edge_feature(), e)) ||
                                            (by_angle && !mesh.is_boundary(e) && std::abs(mesh.calc_dihedral_angle(e)) > sharp);
        }
        for (auto v : mesh.vertices()) mesh.status(v).set_locked(preserve && mesh.property(work.vertex_feature(), v) != 0);
        algo::Region remeshed{mesh, in, feature};
        remesh::Stats st = remesh::isotropic(remeshed, opt, c.progress);
        for (auto v : mesh.vertices()) mesh.status(v).set_locked(false);
        // The selection marks the remeshed part, in the kind it was given.
        if (region) {
            const bool by_faces = region->by_faces;
            for (auto v : mesh.vertices()) mesh.property(work.vertex_selection(), v) = 0;
            for (auto f : mesh.faces()) {
                mesh.property(work.face_selection(), f) = by_faces && mesh.property(in, f);
                if (!by_faces && mesh.property(in, f))
                    for (auto v : mesh.fv_range(f)) mesh.property(work.vertex_selection(), v) = 1;
            }
        }
        mesh.remove_property(in);
        if (feature.is_valid()) mesh.remove_property(feature);
        algo::finish(work, true);
        out = {{"vertices", int64_t(mesh.n_vertices())}, {"faces", int64_t(mesh.n_faces())}, {"splits", int64_t(st.splits)},
               {"collapses", int64_t(st.collapses)}, {"flips", int64_t(st.flips)}, {"edge_length", opt.edge_length}};
    });
    return out;
}

void init(PluginContext& ctx) {
    ctx.info().description = "Isotropic remeshing (Botsch & Kobbelt 2004)";
    ctx.info().interfaces = {"Algorithm"};
    ctx.info().batch_ok = true;
    FunctionSpec f;
    f.plugin = "remesher";
    f.name = "isotropic";
    f.doc = "Remeshes towards edges of length edge_length: each iteration splits edges longer than 4/3 of it, "
            "collapses edges shorter than 4/5, flips edges towards valence 6, relaxes vertices in their tangent "
            "plane and projects them back onto the input surface. Boundary vertices stay (boundary edges may be "
            "split). With selection_only, only the selected faces (or, without a face selection, the faces whose "
            "vertices are all selected) change and the selection then marks the new faces. Returns a dict with "
            "'vertices', 'faces', 'splits', 'collapses', 'flips' and the 'edge_length' used. Undoable.";
    f.long_running = true;
    f.params = {
        required_param("obj", ValueType::Object, "triangle mesh to remesh").of_type("TriangleMesh"),
        param("edge_length", ValueType::Double, "target edge length (default: the current mean edge length)").at_least(0),
        param("iterations", ValueType::Int, "number of split/collapse/flip/relax rounds", int64_t(10)).range(1, 1000),
        param("selection_only", ValueType::Bool, "remesh the selected faces only", false),
        param("preserve_features", ValueType::Bool, "keep the object's feature edges and vertices (edges split only)", false),
        param("feature_angle", ValueType::Double,
              "also keep edges whose dihedral angle exceeds this many degrees (split only)").range(0, 180),
        param("project", ValueType::Bool, "project moved vertices back onto the input surface", true),
    };
    f.fn = isotropic;
    ctx.add_function(std::move(f));
}

}  // namespace

OF_PLUGIN(init)
