// Plug-in file_medit: Medit .mesh volume meshes (read and write).
#include "openflipper/core/plugin_api.h"
#include "openflipper/plugins/file_medit/medit_io.h"

namespace {

void init(of::PluginContext& ctx) {
    ctx.info().description = "Medit .mesh volume meshes (tets, hexes, prisms, pyramids, with references): read and write";
    ctx.info().interfaces = {"File"};
    ctx.info().batch_ok = true;
    ctx.add_file_format({"Medit", "file_medit", {"mesh"}, {"TetrahedralMesh", "HexahedralMesh", "VolumeMesh"},
                         of::io::read_medit, of::io::write_medit});
}

}  // namespace

OF_PLUGIN(init)
