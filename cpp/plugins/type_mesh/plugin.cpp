// type_mesh: registers the TriangleMesh and PolyMesh data types
// (OpenMesh-backed, double precision). Interfaces: Type. Batch: yes.
#include "openflipper/core/plugin_api.h"
#include "openflipper/types/mesh_encoding.h"
#include "openflipper/types/mesh_object.h"

template <class Obj>
static of::TypeInfo mesh_type(std::string name, std::string description) {
    of::TypeInfo t;
    t.name = std::move(name);
    t.description = std::move(description);
    t.hooks.create = [] { return std::make_unique<Obj>(); };
    of::set_mesh_recording_hooks<Obj>(t.hooks);
    return t;
}

static void init(of::PluginContext& ctx) {
    ctx.info().description = "Triangle and polygon meshes (OpenMesh)";
    ctx.info().interfaces = {"Type"};
    ctx.add_type(mesh_type<of::TriangleMeshObject>("TriangleMesh", "triangle mesh with double-precision points (OpenMesh TriMesh)"));
    ctx.add_type(mesh_type<of::PolyMeshObject>("PolyMesh", "polygon mesh with double-precision points (OpenMesh PolyMesh)"));
}

OF_PLUGIN(init)
