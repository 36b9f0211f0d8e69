// type_bspline: registers the BSplineCurve and BSplineSurface data types
// (B-splines and NURBS, cpp/types/bspline_*.h) with their hooks: create,
// info, encode/decode, array views, draw modes, the scene-graph node and
// GPU geometry (bspline_render.h) and the selector (bspline_selector.h).
// Interfaces: Type, Selection. Batch: yes.
#include "bspline_render.h"
#include "bspline_selector.h"
#include "openflipper/core/plugin_api.h"
#include "openflipper/scenegraph/draw_mode.h"
#include "openflipper/scenegraph/node_factory.h"
#include "openflipper/types/bspline_codec.h"

namespace {

of::TypeInfo bspline_type(const char* name, const char* description, std::function<std::unique_ptr<of::DataObject>()> create,
                          std::vector<std::string> draw_modes, bool surface) {
    of::TypeInfo t;
    t.name = name;
    t.description = description;
    t.hooks.create = std::move(create);
    t.hooks.info = of::bspline_info;
    t.hooks.encode = of::encode_bspline;
    t.hooks.decode = of::decode_bspline;
    t.hooks.arrays = of::bspline_arrays;
    t.hooks.assign_array = of::assign_bspline_array;
    t.hooks.draw_modes = std::move(draw_modes);
    t.hooks.node = of::node_factory<of::BSplineNode>();
    t.hooks.gpu = of::bspline_gpu();
    t.hooks.selector = of::sel::bspline_selector(surface);
    return t;
}

void init(of::PluginContext& ctx) {
    ctx.info().description = "B-spline and NURBS curves and surfaces";
    ctx.info().interfaces = {"Type", "Selection"};
    // The type's own draw modes, registered as a third party's would be (the node looks them up by name).
    for (const char* mode : {"control_net", "control_points", "knots"}) of::register_draw_mode(mode);
    ctx.add_type(bspline_type("BSplineCurve", "a B-spline or NURBS curve", [] { return std::make_unique<of::BSplineCurveObject>(); },
                              {"wireframe", "control_net", "control_points", "knots"}, false));
    ctx.add_type(bspline_type("BSplineSurface", "a tensor-product B-spline or NURBS surface",
                              [] { return std::make_unique<of::BSplineSurfaceObject>(); },
                              {"smooth", "flat", "wireframe", "control_net", "control_points", "knots"}, true));
}

}  // namespace

OF_PLUGIN(init)
