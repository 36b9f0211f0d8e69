// postproc_color_depth: implements "PostProcessor" (OpenGL 3.3 core). The
// 2D-plus-depth format of autostereoscopic displays (Philips WOWvx and
// alike): the viewport's left half holds its color, its right half its
// depth as gray, both squeezed to half width (every second column). Gray is
// linear in eye depth between the camera's near (white) and far (black)
// planes; the background is black.
#include "openflipper/core/plugin_api.h"
#include "openflipper/render/pass_targets.h"
#include "openflipper/render/renderer.h"

namespace {

const char* kFragment = R"(#version 330 core
uniform sampler2D u_tex0;  // color
uniform sampler2D u_tex1;  // window depth
uniform vec4 u_rect;       // viewport x0, y0 in GL pixels, width, height
uniform vec4 u_params;     // near, far, orthographic
out vec4 frag_color;
float eye_depth(float d) {
    if (u_params.z > 0.5) return u_params.x + d * (u_params.y - u_params.x);
    float z = d * 2.0 - 1.0;
    return 2.0 * u_params.x * u_params.y / (u_params.y + u_params.x - z * (u_params.y - u_params.x));
}
void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    int x0 = int(u_rect.x), half_width = int(u_rect.z) / 2, column = p.x - x0;
    if (column < half_width) {
        frag_color = texelFetch(u_tex0, ivec2(x0 + 2 * column, p.y), 0);
        return;
    }
    float d = texelFetch(u_tex1, ivec2(x0 + 2 * (column - half_width), p.y), 0).r;
    float gray = d >= 1.0 ? 0.0 : clamp((u_params.y - eye_depth(d)) / (u_params.y - u_params.x), 0.0, 1.0);
    frag_color = vec4(vec3(gray), 1.0);
}
)";

class ColorDepth : public of::PostProcessor {
public:
    std::string name() const override { return "color_depth"; }
    void process(of::PostContext& c) override {
        of::ProgramHandle p = of::fullscreen_program(c.backend, c.shaders, "postproc_color_depth", kFragment, 2);
        float rect[4] = {float(c.x), float(c.gl_y), float(c.width), float(c.height)};
        c.backend.set_uniform("u_rect", rect, 4);
        float params[4] = {float(c.camera.near_plane()), float(c.camera.far_plane()),
                           c.camera.projection() == of::Camera::Projection::Orthographic ? 1.0f : 0.0f, 0.0f};
        c.backend.set_uniform("u_params", params, 4);
        c.backend.draw_fullscreen(p, {c.color, c.depth});
    }
};

void init(of::PluginContext& ctx) {
    ctx.info().description = "2D-plus-depth output for autostereoscopic displays: color and depth side by side";
    ctx.info().interfaces = {"PostProcessor"};
    of::register_post_processor("color_depth", [] { return std::make_unique<ColorDepth>(); });
    ctx.on_shutdown([] { of::unregister_post_processor("color_depth"); });
}

}  // namespace

OF_PLUGIN(init)
