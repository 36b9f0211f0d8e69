// Plug-in file_off: Object File Format meshes (read and write).
#include "openflipper/core/plugin_api.h"
#include "openflipper/plugins/file_off/off_io.h"

namespace {

void init(of::PluginContext& ctx) {
    ctx.info().description = "OFF meshes (OFF, COFF, NOFF, STOFF): read and write";
    ctx.info().interfaces = {"File"};
    ctx.info().batch_ok = true;
    ctx.add_file_format({"OFF", "file_off", {"off"}, {"TriangleMesh", "PolyMesh"}, of::io::read_off, of::io::write_off});
}

}  // namespace

OF_PLUGIN(init)
