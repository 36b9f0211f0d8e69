// Plug-in file_vtk: legacy VTK unstructured grids (read and write).
#include "openflipper/core/plugin_api.h"
#include "openflipper/plugins/file_vtk/vtk_io.h"

namespace {

void init(of::PluginContext& ctx) {
    ctx.info().description = "Legacy VTK .vtk unstructured grids (ASCII and binary): read and write";
    ctx.info().interfaces = {"File"};
    ctx.info().batch_ok = true;
    ctx.add_file_format({"VTK", "file_vtk", {"vtk"}, {"TetrahedralMesh", "HexahedralMesh", "VolumeMesh"}, of::io::read_vtk,
                         of::io::write_vtk});
}

}  // namespace

OF_PLUGIN(init)
