// repair: removes degenerate faces, merges duplicate vertices, makes face
// orientation consistent (outward on closed parts) and recomputes normals
// with a choice of weighting. Interfaces: Algorithm. Batch: yes.
#include "openflipper/core/plugin_api.h"
#include "openflipper/plugins/algorithm_common/mesh_algorithm.h"
#include "openflipper/plugins/repair/array_repair.h"
#include "openflipper/plugins/repair/degenerate_faces.h"
#include "openflipper/plugins/repair/normals.h"
#include "openflipper/types/mesh_build.h"

namespace {

using namespace of;

// Replaces work's mesh by one built from arrays (the builder splits what is
// not manifold and computes normals); returns the vertices it had to split.
template <class Obj>
size_t rebuild(Obj& work, MeshArrays& a) {
    a.vertex_normals.clear();  // stale after merging or flipping: recomputed from the faces
    LoadRepairs report;
    // work takes the new mesh's storage (no copy); the temporary takes the old.
    if constexpr (std::is_same_v<Obj, TriangleMeshObject>) work.swap_data(*build_triangle_mesh(a, &report));
    else work.swap_data(*build_poly_mesh(a, &report));
    return report.split_vertices;
}

Value merge_duplicates(FunctionCall& c) {
    const std::string fn = "repair.merge_duplicate_vertices";
    const double tol = c.get_double("tolerance");
    return algo::visit_mesh_arg(c, fn, "obj", [&](auto& obj) -> Value {
        using Obj = std::remove_reference_t<decltype(obj)>;
        MeshArrays a = to_source_arrays(obj);
        repair::MergeResult r = repair::merge_duplicate_vertices(a, tol);
        ValueDict out{{"merged_vertices", int64_t(r.merged_vertices)}, {"removed_faces", int64_t(r.removed_faces)},
                       {"split_vertices", int64_t(0)}};
        if (r.merged_vertices || r.removed_faces)
            algo::modify(c, obj, fn, UpdateType::Topology | UpdateType::Geometry,
                         [&](Obj& work) { out["split_vertices"] = int64_t(rebuild(work, a)); });
        out["vertices"] = int64_t(obj.mesh().n_vertices());
        out["faces"] = int64_t(obj.mesh().n_faces());
        return out;
    });
}

Value orient(FunctionCall& c) {
    const std::string fn = "repair.orient_faces";
    const bool outward = c.get_bool("outward");
    return algo::visit_mesh_arg(c, fn, "obj", [&](auto& obj) -> Value {
        using Obj = std::remove_reference_t<decltype(obj)>;
        MeshArrays a = to_source_arrays(obj);
        repair::OrientResult r = repair::orient_faces(a, outward);
        ValueDict out{{"flipped_faces", int64_t(r.flipped_faces)}, {"components", int64_t(r.components)}, {"split_vertices", int64_t(0)}};
        if (r.flipped_faces)
            algo::modify(c, obj, fn, UpdateType::Topology | UpdateType::Geometry,
                         [&](Obj& work) { out["split_vertices"] = int64_t(rebuild(work, a)); });
        return out;
    });
}

double diagonal(const TriMesh& m) {
    OpenMesh::Vec3d lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    for (auto v : m.vertices()) lo.minimize(m.point(v)), hi.maximize(m.point(v));
    return m.n_vertices() ? (hi - lo).norm() : 0.0;
}

Value degenerate(FunctionCall& c) {
    const std::string fn = "repair.remove_degenerate_faces";
    auto& obj = algo::triangle_mesh_arg(c, fn);
    const double tol = c.get_double("tolerance") * diagonal(obj.mesh());
    ValueDict out{{"collapses", int64_t(0)}, {"flips", int64_t(0)}, {"deleted_faces", int64_t(0)}};
    if (repair::count_degenerate_faces(obj.mesh(), tol) > 0)
        algo::modify(c, obj, fn, UpdateType::Topology | UpdateType::Geometry, [&](TriangleMeshObject& work) {
            repair::DegenerateResult r = repair::remove_degenerate_faces(work.mesh(), tol);
            out = {{"collapses", int64_t(r.collapses)}, {"flips", int64_t(r.flips)}, {"deleted_faces", int64_t(r.deleted)}};
            algo::finish(work, true);
        });
    out["faces"] = int64_t(obj.mesh().n_faces());
    out["remaining"] = int64_t(repair::count_degenerate_faces(obj.mesh(), tol));
    return out;
}

Value normals(FunctionCall& c) {
    const std::string fn = "repair.recompute_normals";
    const repair::Weighting w = repair::weighting_from(c.get_string("weighting"));
    return algo::visit_mesh_arg(c, fn, "obj", [&](auto& obj) -> Value {
        using Obj = std::remove_reference_t<decltype(obj)>;
        algo::modify(c, obj, fn, UpdateType::Normals, [&](Obj& work) { repair::compute_normals(work.mesh(), w); });
        return ObjectRef{obj.id()};
    });
}

FunctionSpec spec(std::string name, std::string doc, std::vector<ParamSpec> params, std::function<Value(FunctionCall&)> fn) {
    FunctionSpec f;
    f.plugin = "repair";
    f.name = std::move(name);
    f.doc = std::move(doc) + " Undoable.";
    f.params = std::move(params);
    f.fn = std::move(fn);
    return f;
}

void init(PluginContext& ctx) {
    ctx.info().description = "Mesh repair and normals: degenerate faces, duplicate vertices, orientation, normals";
    ctx.info().interfaces = {"Algorithm"};
    ctx.info().batch_ok = true;
    auto mesh = [] { return required_param("obj", ValueType::Object, "mesh to repair"); };
    ctx.add_function(spec(
        "remove_degenerate_faces",
        "Removes triangles whose shortest edge or smallest height is at most tolerance x the bounding-box diagonal: "
        "needles by collapsing their short edge, caps by flipping their long edge, so a closed mesh stays closed; a "
        "face neither fixes is deleted. Returns a dict: 'collapses', 'flips', 'deleted_faces', 'faces', 'remaining'.",
        {required_param("obj", ValueType::Object, "triangle mesh").of_type("TriangleMesh"),
         param("tolerance", ValueType::Double, "length tolerance relative to the bounding-box diagonal", 1e-8).range(0, 1)},
        degenerate));
    ctx.add_function(spec(
        "merge_duplicate_vertices",
        "Makes vertices closer than `tolerance` (absolute; 0: equal coordinates) one vertex at the position of the "
        "lowest index, drops faces left with fewer than 3 distinct vertices and duplicate faces, and rebuilds the mesh "
        "(what is then not manifold is split again). Returns a dict: 'merged_vertices', 'removed_faces', "
        "'split_vertices', 'vertices', 'faces'.",
        {mesh(), param("tolerance", ValueType::Double, "merge distance (absolute)", 0.0).at_least(0)}, merge_duplicates));
    ctx.add_function(spec(
        "orient_faces",
        "Flips faces so that neighbours across every manifold edge agree (breadth first from the lowest face of each "
        "component, which keeps its orientation); with outward=True a closed component with negative volume is "
        "flipped as a whole. Returns a dict: 'flipped_faces', 'components', 'split_vertices'.",
        {mesh(), param("outward", ValueType::Bool, "orient closed components outward", true)}, orient));
    ctx.add_function(spec(
        "recompute_normals",
        "Recomputes unit face normals (Newell's method) and unit vertex normals as the weighted sum of the normals "
        "of the faces around each vertex: 'uniform', 'area' or 'angle' (interior angle at the vertex). Returns the "
        "object.",
        {mesh(), param("weighting", ValueType::String, "face weights at a vertex", std::string("angle"))
                     .one_of({"uniform", "area", "angle"})},
        normals));
}

}  // namespace

OF_PLUGIN(init)
