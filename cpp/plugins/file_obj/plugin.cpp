// Plug-in file_obj: Wavefront OBJ meshes (read and write).
#include "openflipper/core/plugin_api.h"
#include "openflipper/plugins/file_obj/obj_io.h"

namespace {

void init(of::PluginContext& ctx) {
    ctx.info().description = "Wavefront OBJ meshes: read and write";
    ctx.info().interfaces = {"File"};
    ctx.info().batch_ok = true;
    ctx.add_file_format({"OBJ", "file_obj", {"obj"}, {"TriangleMesh", "PolyMesh"}, of::io::read_obj, of::io::write_obj});
}

}  // namespace

OF_PLUGIN(init)
