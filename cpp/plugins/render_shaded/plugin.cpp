// render_shaded: implements "Renderer" (OpenGL 4.3 core). The render-object
// path: Blinn-Phong with up to 8 lights; flat, smooth, wireframe, hidden
// line, points, vertex and face colors, selection highlight. All of it is
// the base class; this renderer only names itself.
#include "openflipper/core/plugin_api.h"
#include "openflipper/render/renderer.h"

namespace {

class ShadedRenderer : public of::Renderer {
public:
    std::string name() const override { return "shaded"; }
};

void init(of::PluginContext& ctx) {
    ctx.info().description = "Shaded renderer: render objects, sorted, Blinn-Phong";
    ctx.info().interfaces = {"Renderer"};
    of::register_renderer("shaded", [] { return std::make_unique<ShadedRenderer>(); });
    ctx.on_shutdown([] { of::unregister_renderer("shaded"); });
}

}  // namespace

OF_PLUGIN(init)
