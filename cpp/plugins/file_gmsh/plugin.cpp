// Plug-in file_gmsh: Gmsh .msh volume meshes, MSH 2.x and 4.1, ASCII and binary (read and write).
#include "openflipper/core/plugin_api.h"
#include "openflipper/plugins/file_gmsh/msh_io.h"

namespace {

void init(of::PluginContext& ctx) {
    ctx.info().description = "Gmsh .msh volume meshes (MSH 2.x and 4.1, ASCII and binary): read and write (4.1)";
    ctx.info().interfaces = {"File"};
    ctx.info().batch_ok = true;
    ctx.add_file_format({"Gmsh", "file_gmsh", {"msh"}, {"TetrahedralMesh", "HexahedralMesh", "VolumeMesh"},
                         of::io::read_msh, of::io::write_msh});
}

}  // namespace

OF_PLUGIN(init)
