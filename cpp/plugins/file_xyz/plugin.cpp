// Plug-in file_xyz: XYZ and PTS text point clouds (read and write).
#include "openflipper/core/plugin_api.h"
#include "openflipper/plugins/file_xyz/xyz_io.h"

namespace {

void init(of::PluginContext& ctx) {
    ctx.info().description = "XYZ and PTS text point clouds: read and write";
    ctx.info().interfaces = {"File"};
    ctx.info().batch_ok = true;
    ctx.add_file_format({"XYZ", "file_xyz", {"xyz"}, {"PointCloud"}, of::io::read_xyz, of::io::write_xyz});
    ctx.add_file_format({"PTS", "file_xyz", {"pts"}, {"PointCloud"}, of::io::read_pts, of::io::write_pts});
}

}  // namespace

OF_PLUGIN(init)
