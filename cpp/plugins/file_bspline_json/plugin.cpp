// Plug-in file_bspline_json: B-spline curves and surfaces as JSON (the
// native format, read and written exactly; the sibl and geomdl dialects,
// read). See bspline_json.h for the formats. Interfaces: File. Batch: yes.
#include "openflipper/core/plugin_api.h"
#include "openflipper/plugins/file_bspline_json/bspline_json.h"

namespace {

void init(of::PluginContext& ctx) {
    ctx.info().description = "B-spline JSON (native, sibl, geomdl): read; native: write";
    ctx.info().interfaces = {"File"};
    ctx.info().batch_ok = true;
    ctx.add_file_format({"B-spline JSON", "file_bspline_json", {"json"}, {"BSplineCurve", "BSplineSurface"},
                         [](const std::string& path, const of::FileOptions&) { return of::io::read_bspline_json(path); },
                         [](const of::DataObject& obj, const std::string& path, const of::FileOptions&) {
                             of::io::write_bspline_json(obj, path);
                         }});
}

}  // namespace

OF_PLUGIN(init)
