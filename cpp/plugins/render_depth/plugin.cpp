// render_depth: implements "Renderer" (OpenGL 3.3 core). Debug renderer:
// gray = window depth of the fragment (white = far).
#include "openflipper/core/plugin_api.h"
#include "openflipper/render/renderer.h"

namespace {

class DepthRenderer : public of::Renderer {
public:
    std::string name() const override { return "depth"; }
    int required_gl_version() const override { return 33; }

protected:
    void customize(of::RenderObject& ro) override {
        bool points = ro.shader.points;
        ro.shader = of::ShaderDesc{};
        ro.shader.shading = "depth";
        ro.shader.points = points;
        ro.face_data = ro.face_selection = {};
    }
};

void init(of::PluginContext& ctx) {
    ctx.info().description = "Debug renderer: window depth as gray";
    ctx.info().interfaces = {"Renderer"};
    of::register_renderer("depth", [] { return std::make_unique<DepthRenderer>(); });
    ctx.on_shutdown([] { of::unregister_renderer("depth"); });
}

}  // namespace

OF_PLUGIN(init)
