// Plug-in file_stl: STL triangle meshes, ASCII and binary (read and write).
#include "openflipper/core/plugin_api.h"
#include "openflipper/plugins/file_stl/stl_io.h"

namespace {

void init(of::PluginContext& ctx) {
    ctx.info().description = "STL triangle meshes (ASCII and binary, vertices welded): read and write";
    ctx.info().interfaces = {"File"};
    ctx.info().batch_ok = true;
    ctx.add_file_format({"STL", "file_stl", {"stl"}, {"TriangleMesh", "PolyMesh"}, of::io::read_stl, of::io::write_stl});
}

}  // namespace

OF_PLUGIN(init)
