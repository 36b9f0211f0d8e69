// holefiller: closes boundary loops of triangle meshes with a
// minimum-weight triangulation (Liepa 2003), refined to the surrounding
// edge length and faired, leaving a manifold mesh: all holes (up to a size)
// or the one through a given boundary halfedge or vertex.
// Interfaces: Algorithm. Batch: yes.
#include "openflipper/core/plugin_api.h"
#include "openflipper/plugins/algorithm_common/mesh_algorithm.h"
#include "openflipper/plugins/holefiller/hole_filler.h"
#include "openflipper/plugins/holefiller/hole_triangulation.h"

namespace {

using namespace of;

holes::FillOptions options(FunctionCall& c) { return {c.get_bool("refine"), c.get_bool("fair")}; }

ValueDict fill_counts(int64_t filled, int64_t failed, size_t left_open, int64_t added_faces, int64_t added_vertices) {
    return {{"filled", filled}, {"failed", failed}, {"left_open", int64_t(left_open)}, {"added_faces", added_faces},
            {"added_vertices", added_vertices}};
}

// Fills the loops through `starts` on a copy of obj; returns the counts.
ValueDict fill(FunctionCall& c, TriangleMeshObject& obj, const std::string& fn, const std::vector<int>& starts,
                size_t left_open) {
    const holes::FillOptions opt = options(c);
    int64_t filled = 0, failed = 0, added_faces = 0, added_vertices = 0;
    algo::modify(c, obj, fn, UpdateType::Topology | UpdateType::Geometry, [&](TriangleMeshObject& work) {
        TriMesh& mesh = work.mesh();
        OpenMesh::FPropHandleT<uint8_t> in;
        mesh.add_property(in);
        for (auto f : mesh.faces()) mesh.property(in, f) = 0;
        for (size_t i = 0; i < starts.size(); ++i) {
            c.progress.check_cancel();
            c.progress.report(double(i) / double(starts.size()), "hole " + std::to_string(i + 1) + " of " + std::to_string(starts.size()));
            auto r = holes::fill_loop(mesh, TriMesh::HalfedgeHandle(starts[i]), in, opt, c.progress);
            ++(r.filled ? filled : failed);
            added_faces += int64_t(r.faces), added_vertices += int64_t(r.vertices);
        }
        mesh.remove_property(in);
        algo::finish(work, true);
    });
    return fill_counts(filled, failed, left_open, added_faces, added_vertices);
}

Value fill_all(FunctionCall& c) {
    const std::string fn = "holefiller.fill_all_holes";
    auto& obj = algo::triangle_mesh_arg(c, fn);
    const size_t max_edges = c.has("max_edges") ? size_t(c.get_int("max_edges")) : SIZE_MAX;
    std::vector<int> starts;
    size_t left_open = 0;
    for (const auto& loop : holes::boundary_loops(obj.mesh())) {
        if (loop.size() > max_edges) ++left_open;
        else starts.push_back(loop.front().idx());
    }
    if (starts.empty())
        return fill_counts(0, 0, left_open, 0, 0);
    return fill(c, obj, fn, starts, left_open);
}

Value fill_one(FunctionCall& c) {
    const std::string fn = "holefiller.fill_hole";
    auto& obj = algo::triangle_mesh_arg(c, fn);
    const TriMesh& mesh = obj.mesh();
    if (c.has("halfedge") == c.has("vertex")) throw InvalidInput(fn + ": give exactly one of halfedge or vertex");
    TriMesh::HalfedgeHandle h;
    if (c.has("halfedge")) {
        int64_t i = c.get_int("halfedge");
        if (i < 0 || size_t(i) >= mesh.n_halfedges())
            throw IndexOutOfRange(fn + ": halfedge " + std::to_string(i) + " out of range (the mesh has " +
                                  std::to_string(mesh.n_halfedges()) + ")");
        h = TriMesh::HalfedgeHandle(int(i));
        if (!mesh.is_boundary(h)) h = mesh.opposite_halfedge_handle(h);
        if (!mesh.is_boundary(h)) throw InvalidInput(fn + ": halfedge " + std::to_string(i) + " is not on a boundary");
    } else {
        int64_t i = c.get_int("vertex");
        if (i < 0 || size_t(i) >= mesh.n_vertices())
            throw IndexOutOfRange(fn + ": vertex " + std::to_string(i) + " out of range (the mesh has " +
                                  std::to_string(mesh.n_vertices()) + ")");
        const TriMesh::VertexHandle v{int(i)};
        int loops = 0;
        for (auto o : mesh.voh_range(v))
            if (mesh.is_boundary(o)) h = o, ++loops;
        if (loops == 0) throw InvalidInput(fn + ": vertex " + std::to_string(i) + " is not on a boundary");
        if (loops > 1)
            throw InvalidInput(fn + ": vertex " + std::to_string(i) + " is on " + std::to_string(loops) +
                               " boundary loops; pass one of its boundary halfedges instead");
    }
    return fill(c, obj, fn, {h.idx()}, 0);
}

void init(PluginContext& ctx) {
    ctx.info().description = "Hole filling (minimum-weight triangulation, refinement, fairing)";
    ctx.info().interfaces = {"Algorithm"};
    ctx.info().batch_ok = true;
    auto common = [] {
        return std::vector<ParamSpec>{
            required_param("obj", ValueType::Object, "triangle mesh with holes").of_type("TriangleMesh"),
            param("refine", ValueType::Bool, "refine the patch to the mean edge length around the hole", true),
            param("fair", ValueType::Bool, "fair the patch (bi-Laplacian) so it joins the surface smoothly", true),
        };
    };
    const std::string result = " Returns a dict: 'filled', 'failed' (loops that cannot be closed without a "
                               "non-manifold edge; left as they were), 'left_open', 'added_faces', 'added_vertices'. "
                               "Undoable.";
    FunctionSpec all;
    all.plugin = "holefiller";
    all.name = "fill_all_holes";
    all.doc = "Closes every boundary loop (with at most max_edges edges): a triangulation minimising the largest "
              "dihedral angle, then the area (Liepa 2003), refined to the loop's mean edge length and faired." + result;
    all.long_running = true;
    all.params = common();
    all.params.push_back(param("max_edges", ValueType::Int, "leave loops with more edges open (default: fill all)").at_least(3));
    all.fn = fill_all;
    ctx.add_function(all);

    FunctionSpec one;
    one.plugin = "holefiller";
    one.name = "fill_hole";
    one.doc = "Closes the boundary loop through a boundary halfedge (or its opposite) or a boundary vertex, as "
              "fill_all_holes does." + result;
    one.long_running = true;
    one.params = common();
    one.params.push_back(param("halfedge", ValueType::Int, "index of a halfedge on the loop (or of its opposite)"));
    one.params.push_back(param("vertex", ValueType::Int, "index of a vertex on the loop (on exactly one loop)"));
    one.fn = fill_one;
    ctx.add_function(one);
}

}  // namespace

OF_PLUGIN(init)
