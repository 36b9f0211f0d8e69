// postproc_sobel: implements "PostProcessor" (OpenGL 3.3 core). Feature
// edges from discontinuities of linearized depth and of the image
// (normals/shading), found with a Sobel filter and drawn dark over the color.
#include "openflipper/core/plugin_api.h"
#include "openflipper/render/renderer.h"

namespace {

const char* kVertex = R"(#version 330 core
void main() {
    vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
)";

const char* kFragment = R"(#version 330 core
uniform sampler2D u_color;
uniform sampler2D u_depth;
uniform vec4 u_params;  // near, far, orthographic, threshold
uniform vec4 u_rect;    // viewport x0, y0, x1, y1 in GL pixels (inclusive)
out vec4 frag_color;
ivec2 clampv(ivec2 p) { return clamp(p, ivec2(u_rect.xy), ivec2(u_rect.zw)); }
float lin(ivec2 q) {
    ivec2 p = clampv(q);
    float d = texelFetch(u_depth, p, 0).r;
    if (d >= 1.0) return u_params.y;
    if (u_params.z > 0.5) return u_params.x + d * (u_params.y - u_params.x);
    float z = d * 2.0 - 1.0;
    return 2.0 * u_params.x * u_params.y / (u_params.y + u_params.x - z * (u_params.y - u_params.x));
}
float lum(ivec2 p) { return dot(texelFetch(u_color, clampv(p), 0).rgb, vec3(0.299, 0.587, 0.114)); }
void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    float gx = 0.0, gy = 0.0, cx = 0.0, cy = 0.0;
    float kx[9] = float[](-1.0, 0.0, 1.0, -2.0, 0.0, 2.0, -1.0, 0.0, 1.0);
    float ky[9] = float[](-1.0, -2.0, -1.0, 0.0, 0.0, 0.0, 1.0, 2.0, 1.0);
    float center = lin(p);
    for (int j = -1; j <= 1; ++j)
        for (int i = -1; i <= 1; ++i) {
            int k = (j + 1) * 3 + (i + 1);
            float d = lin(p + ivec2(i, j)) / max(center, 1e-6);
            float c = lum(p + ivec2(i, j));
            gx += kx[k] * d; gy += ky[k] * d;
            cx += kx[k] * c; cy += ky[k] * c;
        }
    float edge = max(step(u_params.w, length(vec2(gx, gy))), step(0.35, length(vec2(cx, cy))));
    vec4 color = texelFetch(u_color, p, 0);
    frag_color = vec4(mix(color.rgb, vec3(0.0), edge), color.a);
}
)";

class Sobel : public of::PostProcessor {
public:
    std::string name() const override { return "sobel"; }
    void process(of::PostContext& c) override {
        of::ProgramHandle p = c.shaders.get_custom("postproc_sobel", kVertex, kFragment);
        c.backend.use_program(p);
        c.backend.set_uniform_int("u_color", 0);
        c.backend.set_uniform_int("u_depth", 1);
        float params[4] = {float(c.camera.near_plane()), float(c.camera.far_plane()),
                           c.camera.projection() == of::Camera::Projection::Orthographic ? 1.0f : 0.0f, 0.08f};
        c.backend.set_uniform("u_params", params, 4);
        float rect[4] = {float(c.x), float(c.gl_y), float(c.x + c.width - 1), float(c.gl_y + c.height - 1)};
        c.backend.set_uniform("u_rect", rect, 4);
        c.backend.draw_fullscreen(p, {c.color, c.depth});
    }
};

void init(of::PluginContext& ctx) {
    ctx.info().description = "Sobel feature edges from depth and shading discontinuities";
    ctx.info().interfaces = {"PostProcessor"};
    of::register_post_processor("sobel", [] { return std::make_unique<Sobel>(); });
    ctx.on_shutdown([] { of::unregister_post_processor("sobel"); });
}

}  // namespace

OF_PLUGIN(init)
