// Plug-in file_ply: Stanford PLY meshes and point clouds (read and write).
#include "openflipper/core/plugin_api.h"
#include "openflipper/plugins/file_ply/ply_io.h"

namespace {

void init(of::PluginContext& ctx) {
    ctx.info().description = "Stanford PLY meshes and point clouds (ASCII and binary): read and write";
    ctx.info().interfaces = {"File"};
    ctx.info().batch_ok = true;
    ctx.add_file_format(
        {"PLY", "file_ply", {"ply"}, {"TriangleMesh", "PolyMesh", "PointCloud"}, of::io::read_ply, of::io::write_ply});
}

}  // namespace

OF_PLUGIN(init)
