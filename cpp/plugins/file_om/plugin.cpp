// Plug-in file_om: OpenMesh's native OM format (read and write through OpenMesh).
#include "openflipper/core/plugin_api.h"
#include "openflipper/plugins/file_om/om_io.h"

namespace {

void init(of::PluginContext& ctx) {
    ctx.info().description = "OpenMesh OM meshes (through OpenMesh's IO): read and write";
    ctx.info().interfaces = {"File"};
    ctx.info().batch_ok = true;
    ctx.add_file_format({"OM", "file_om", {"om"}, {"TriangleMesh", "PolyMesh"}, of::io::read_om, of::io::write_om});
}

}  // namespace

OF_PLUGIN(init)
