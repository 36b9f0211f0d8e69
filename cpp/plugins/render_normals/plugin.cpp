// render_normals: implements "Renderer" (OpenGL 3.3 core). Debug renderer:
// surfaces colored by their eye-space normal (n * 0.5 + 0.5).
#include "openflipper/core/plugin_api.h"
#include "openflipper/render/renderer.h"
#include "openflipper/render/shader_gen.h"

namespace {

class NormalsRenderer : public of::Renderer {
public:
    std::string name() const override { return "normals"; }
    int required_gl_version() const override { return 33; }

protected:
    void customize(of::RenderObject& ro) override {
        if (ro.primitive != of::Primitive::Triangles || !ro.state.color_write) return;
        bool flat = ro.shader.shading == "flat";
        ro.shader = of::ShaderDesc{};
        ro.shader.shading = "normals";
        ro.shader.modifiers.clear();
        ro.face_data = ro.face_selection = {};
        if (flat) ro.shader.modifiers.push_back("flat_normals");
    }
};

void init(of::PluginContext& ctx) {
    ctx.info().description = "Debug renderer: eye-space normals as colors";
    ctx.info().interfaces = {"Renderer"};
    of::register_shader_modifier({"flat_normals", "", "", "", "", "n = normalize(cross(dFdx(v_pos_eye), dFdy(v_pos_eye)));", "", ""});
    of::register_renderer("normals", [] { return std::make_unique<NormalsRenderer>(); });
    ctx.on_shutdown([] { of::unregister_renderer("normals"); });
}

}  // namespace

OF_PLUGIN(init)
