#include "openflipper/render/stereo.h"

#include "openflipper/core/errors.h"
#include "openflipper/render/pass_targets.h"

namespace of {

namespace {

const char* kCompose = R"(#version 330 core
uniform sampler2D u_tex0;  // left eye
uniform sampler2D u_tex1;  // right eye
uniform mat3 u_left;
uniform mat3 u_right;
out vec4 frag_color;
void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec4 l = texelFetch(u_tex0, p, 0), r = texelFetch(u_tex1, p, 0);
    frag_color = vec4(clamp(u_left * l.rgb + u_right * r.rgb, 0.0, 1.0), max(l.a, r.a));
}
)";

// Row-major to GL's column-major.
std::array<float, 9> columns(const std::array<float, 9>& m) { return {m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]}; }

}  // namespace

StereoMode parse_stereo_mode(const std::string& name) {
    for (StereoMode m : {StereoMode::Off, StereoMode::Anaglyph, StereoMode::AnaglyphDubois, StereoMode::SideBySide, StereoMode::TopBottom})
        if (name == stereo_mode_name(m)) return m;
    throw InvalidInput("unknown stereo mode '" + name + "' (valid: off, anaglyph, anaglyph_dubois, side_by_side, top_bottom)");
}

const char* stereo_mode_name(StereoMode m) {
    switch (m) {
        case StereoMode::Off: return "off";
        case StereoMode::Anaglyph: return "anaglyph";
        case StereoMode::AnaglyphDubois: return "anaglyph_dubois";
        case StereoMode::SideBySide: return "side_by_side";
        case StereoMode::TopBottom: return "top_bottom";
    }
    return "off";
}

std::array<ViewportRect, 2> stereo_eye_rects(StereoMode m, const ViewportRect& r) {
    if (m == StereoMode::SideBySide) {
        int half = r.width / 2;
        return {ViewportRect{r.x, r.y, half, r.height}, ViewportRect{r.x + half, r.y, r.width - half, r.height}};
    }
    if (m == StereoMode::TopBottom) {
        int half = r.height / 2;
        return {ViewportRect{r.x, r.y, r.width, half}, ViewportRect{r.x, r.y + half, r.width, r.height - half}};
    }
    return {r, r};
}

AnaglyphMatrices anaglyph_matrices(StereoMode m) {
    if (m == StereoMode::AnaglyphDubois)
        return {{0.456100f, 0.500484f, 0.176381f, -0.0400822f, -0.0378246f, -0.0157589f, -0.0152161f, -0.0205971f, -0.00546856f},
                {-0.0434706f, -0.0879388f, -0.00155529f, 0.378476f, 0.73364f, -0.0184503f, -0.0721527f, -0.112961f, 1.2264f}};
    return {{1, 0, 0, 0, 0, 0, 0, 0, 0}, {0, 0, 0, 0, 1, 0, 0, 0, 1}};
}

void compose_anaglyph(Backend& b, ShaderCache& shaders, TargetHandle target, const ViewportRect& r, TextureHandle left,
                      TextureHandle right, const AnaglyphMatrices& m) {
    b.bind_target(target, r.x, r.y, r.width, r.height);
    ProgramHandle p = fullscreen_program(b, shaders, "stereo.anaglyph", kCompose, 2);
    auto l = columns(m.left), rr = columns(m.right);
    b.set_uniform("u_left", l.data(), 9);
    b.set_uniform("u_right", rr.data(), 9);
    b.draw_fullscreen(p, {left, right});
}

}  // namespace of
