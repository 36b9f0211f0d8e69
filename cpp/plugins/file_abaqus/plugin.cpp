// Plug-in file_abaqus: Abaqus .inp meshes (read and write).
#include "openflipper/core/plugin_api.h"
#include "openflipper/plugins/file_abaqus/abaqus_io.h"

namespace {

void init(of::PluginContext& ctx) {
    ctx.info().description = "Abaqus .inp meshes (nodes, solid and shell elements, element sets): read and write";
    ctx.info().interfaces = {"File"};
    ctx.info().batch_ok = true;
    ctx.add_file_format({"Abaqus", "file_abaqus", {"inp"}, {"TetrahedralMesh", "HexahedralMesh", "VolumeMesh"},
                         of::io::read_inp, of::io::write_inp});
}

}  // namespace

OF_PLUGIN(init)
