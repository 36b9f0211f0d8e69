// type_mesh: registers the TriangleMesh and PolyMesh data types
// (OpenMesh-backed, double precision). Interfaces: Type. Batch: yes.
#include "openflipper/core/plugin_api.h"
#include "openflipper/types/mesh_object.h"

static void init(of::PluginContext& ctx) {
    ctx.info().description = "Triangle and polygon meshes (OpenMesh)";
    ctx.info().interfaces = {"Type"};
    ctx.add_type({"TriangleMesh", "triangle mesh with double-precision points (OpenMesh TriMesh)",
                  [] { return std::make_unique<of::TriangleMeshObject>(); }});
    ctx.add_type({"PolyMesh", "polygon mesh with double-precision points (OpenMesh PolyMesh)",
                  [] { return std::make_unique<of::PolyMeshObject>(); }});
}

OF_PLUGIN(init)
