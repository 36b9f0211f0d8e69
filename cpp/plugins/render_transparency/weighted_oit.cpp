#include "weighted_oit.h"

#include "openflipper/render/pass_targets.h"
#include "openflipper/render/shader_gen.h"
#include "translucency.h"

namespace of::transparency {

namespace {

constexpr int kUnitOpaqueDepth = 1;

const char* kDeclarations = R"(
uniform sampler2D u_opaque_depth;
layout(location = 1) out vec4 oit_revealage;
)";

const char* kBegin = R"(
    if (gl_FragCoord.z >= texelFetch(u_opaque_depth, ivec2(gl_FragCoord.xy), 0).r) discard;
)";

// Output 0: (rgb * a, a) * w summed; output 1: a, multiplying the revealage by 1 - a.
const char* kEnd = R"(
    vec4 oit_c = frag_color;
    float oit_z = -v_pos_eye.z;
    float oit_w = oit_c.a * clamp(10.0 / (1e-5 + pow(oit_z / 5.0, 2.0) + pow(oit_z / 200.0, 6.0)), 1e-2, 3e3);
    frag_color = vec4(oit_c.rgb * oit_c.a, oit_c.a) * oit_w;
    oit_revealage = vec4(oit_c.a);
)";

// The weighted mean color with alpha 1 - revealage, blended over the opaque image.
const char* kComposite = R"(#version 330 core
uniform sampler2D u_tex0;  // accumulation
uniform sampler2D u_tex1;  // revealage
out vec4 frag_color;
void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    float revealage = texelFetch(u_tex1, p, 0).r;
    if (revealage >= 1.0) discard;
    vec4 accum = texelFetch(u_tex0, p, 0);
    frag_color = vec4(accum.rgb / max(accum.a, 1e-5), 1.0 - revealage);
}
)";

}  // namespace

void WeightedOit::register_modifier() { register_shader_modifier({"weighted_oit", "", "", "", kDeclarations, kBegin, kEnd, ""}); }

void WeightedOit::draw_frame(Frame& f, std::vector<RenderObject>& sorted) {
    std::vector<RenderObject> layers = take_translucent(sorted);
    submit(f, sorted);
    if (layers.empty()) return;
    Backend& b = f.backend;
    b.resolve(f.target, f.x, f.y, f.width, f.height);
    TextureHandle opaque_depth = b.target_depth(f.target);
    TargetHandle oit = pass_target(b, "wboit", f.target_width, f.target_height, {TextureFormat::RGBA16F, TextureFormat::R32F});
    for (RenderObject& ro : layers) {
        make_layer(ro, "weighted_oit", BlendFunc::WeightedOit, f.shaders, 2);
        ro.textures[kUnitOpaqueDepth] = opaque_depth;
        ro.int_uniforms["u_opaque_depth"] = kUnitOpaqueDepth;
    }
    b.bind_target(oit, f.x, f.y, f.width, f.height);
    b.clear_attachments({{0, 0, 0, 0}, {1, 1, 1, 1}});
    submit(f, layers);
    f.stats.passes = 1;
    b.bind_target(f.target, f.x, f.y, f.width, f.height);
    b.draw_fullscreen_blended(fullscreen_program(f.backend, f.shaders, "wboit.composite", kComposite, 2), {b.pass_texture(oit, 0), b.pass_texture(oit, 1)},
                              BlendFunc::Alpha);
}

}  // namespace of::transparency
