// Plug-in file_hedra: cinolib .hedra polyhedral meshes (read and write).
#include "openflipper/core/plugin_api.h"
#include "openflipper/plugins/file_hedra/hedra_io.h"

namespace {

void init(of::PluginContext& ctx) {
    ctx.info().description = "cinolib .hedra polyhedral volume meshes: read and write";
    ctx.info().interfaces = {"File"};
    ctx.info().batch_ok = true;
    ctx.add_file_format({"HEDRA", "file_hedra", {"hedra"}, {"TetrahedralMesh", "HexahedralMesh", "VolumeMesh"},
                         of::io::read_hedra, of::io::write_hedra});
}

}  // namespace

OF_PLUGIN(init)
