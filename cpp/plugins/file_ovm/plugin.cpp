// Plug-in file_ovm: OpenVolumeMesh .ovm (ASCII) and .ovmb (binary) files (read and write).
#include "openflipper/core/plugin_api.h"
#include "openflipper/plugins/file_ovm/ovm_io.h"

namespace {

void init(of::PluginContext& ctx) {
    ctx.info().description = "OpenVolumeMesh .ovm (ASCII) and .ovmb (binary) volume meshes with properties: read and write";
    ctx.info().interfaces = {"File"};
    ctx.info().batch_ok = true;
    const std::vector<std::string> types = {"TetrahedralMesh", "HexahedralMesh", "VolumeMesh"};
    ctx.add_file_format({"OpenVolumeMesh", "file_ovm", {"ovm"}, types, of::io::read_ovm, of::io::write_ovm});
    ctx.add_file_format({"OpenVolumeMesh binary", "file_ovm", {"ovmb"}, types, of::io::read_ovmb, of::io::write_ovmb});
}

}  // namespace

OF_PLUGIN(init)
