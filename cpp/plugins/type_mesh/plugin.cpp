// type_mesh: registers the TriangleMesh and PolyMesh data types
// (OpenMesh-backed, double precision) with their hooks: info, the
// recorder's encode / decode / arrays / assign_array / derive
// (types/mesh_encoding.h), every draw mode, the scene-graph node (MeshNode),
// GPU geometry (render/mesh_gpu.h) and the selector (vertices, edges,
// halfedges, faces). Interfaces: Type, Selection.
// Batch: yes.
#include "openflipper/core/plugin_api.h"
#include "openflipper/render/mesh_gpu.h"
#include "openflipper/scenegraph/mesh_node.h"
#include "openflipper/scenegraph/node_factory.h"
#include "openflipper/selection/selectors.h"
#include "openflipper/types/mesh_encoding.h"
#include "openflipper/types/mesh_object.h"
#include "openflipper/types/mesh_object_info.h"

namespace {

using namespace of;

// The counts and measures of m.info() (mesh_object_info.h: the mesh as it
// is, with what its load repaired), flat: the type table's dicts hold scalars.
template <class Obj>
ValueDict mesh_info(const DataObject& obj) {
    const MeshInfo i = mesh_object_info(static_cast<const Obj&>(obj));
    auto count = [](size_t n) { return Scalar(int64_t(n)); };
    return {{"vertices", count(i.vertices)},
            {"edges", count(i.edges)},
            {"faces", count(i.faces)},
            {"area", i.area},
            {"volume", i.volume ? Scalar(*i.volume) : Scalar()},
            {"components", count(i.components)},
            {"boundary_loops", count(i.boundary_loops)},
            {"genus", i.genus ? Scalar(int64_t(*i.genus)) : Scalar()},
            {"non_manifold_edges", count(i.non_manifold_edges)},
            {"non_manifold_vertices", count(i.non_manifold_vertices)},
            {"unreferenced_vertices", count(i.unreferenced_vertices)},
            {"load_repairs.split_vertices", count(i.load_repairs.split_vertices)},
            {"load_repairs.dropped_faces", count(i.load_repairs.dropped_faces)},
            {"load_repairs.split_polygons", count(i.load_repairs.split_polygons)}};
}

template <class Obj>
TypeInfo mesh_type(std::string name, std::string description, std::shared_ptr<const GpuGeometryBuilder> gpu,
                   std::shared_ptr<const sel::Selector> selector) {
    TypeInfo t;
    t.name = std::move(name);
    t.description = std::move(description);
    t.hooks.create = [] { return std::make_unique<Obj>(); };
    t.hooks.info = mesh_info<Obj>;
    t.hooks.draw_modes = builtin_draw_mode_names();
    t.hooks.node = node_factory<MeshNode>();
    t.hooks.gpu = std::move(gpu);
    t.hooks.selector = std::move(selector);
    set_mesh_recording_hooks<Obj>(t.hooks);
    return t;
}

void init(PluginContext& ctx) {
    ctx.info().description = "Triangle and polygon meshes (OpenMesh)";
    ctx.info().interfaces = {"Type", "Selection"};
    ctx.add_type(mesh_type<TriangleMeshObject>("TriangleMesh", "triangle mesh with double-precision points (OpenMesh TriMesh)",
                                               triangle_mesh_gpu(), sel::triangle_mesh_selector()));
    ctx.add_type(mesh_type<PolyMeshObject>("PolyMesh", "polygon mesh with double-precision points (OpenMesh PolyMesh)",
                                           poly_mesh_gpu(), sel::poly_mesh_selector()));
}

}  // namespace

OF_PLUGIN(init)
