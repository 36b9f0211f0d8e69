// Plug-in file_bezier_patches: Newell's Bezier patch files (Utah teapot,
// teacup, teaspoon), read as a Group of bicubic BSplineSurfaces. The files
// have no extension: the reader takes files without one (and ".bpatch")
// and refuses, naming the file, those that do not start like a patch file.
// Interfaces: File. Batch: yes.
#include "openflipper/core/plugin_api.h"
#include "openflipper/plugins/file_bezier_patches/bezier_patches.h"

namespace {

void init(of::PluginContext& ctx) {
    ctx.info().description = "Newell Bezier patch files (teapot, teacup, teaspoon): read";
    ctx.info().interfaces = {"File"};
    ctx.info().batch_ok = true;
    ctx.add_file_format({"Bezier patches", "file_bezier_patches", {"", "bpatch"}, {},
                         [](const std::string& path, const of::FileOptions&) { return of::io::read_bezier_patches(path); }, {}});
}

}  // namespace

OF_PLUGIN(init)
