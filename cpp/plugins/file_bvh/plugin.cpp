// Plug-in file_bvh: BVH motion capture (Biovision hierarchy + motion), read and write.
#include "openflipper/core/plugin_api.h"
#include "openflipper/plugins/file_bvh/bvh_io.h"

namespace {

void init(of::PluginContext& ctx) {
    ctx.info().description = "BVH motion capture (skeleton + one animation): read and write";
    ctx.info().interfaces = {"File"};
    ctx.info().batch_ok = true;
    ctx.add_file_format({"BVH", "file_bvh", {"bvh"}, {"Skeleton"}, of::io::read_bvh, of::io::write_bvh});
}

}  // namespace

OF_PLUGIN(init)
