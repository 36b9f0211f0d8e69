#include "dual_depth_peeling.h"

#include <algorithm>

#include "openflipper/render/pass_targets.h"
#include "openflipper/render/shader_gen.h"
#include "translucency.h"

namespace of::transparency {

namespace {

constexpr int kMaxPasses = 64;

// Texture units of the peel inputs (unit 0 stays the object's own texture).
constexpr int kUnitDepth = 1, kUnitFront = 2, kUnitOpaqueDepth = 3;

// Outputs: 0 the (-z, z) depths for the next pass (max blended), 1 the front
// color (premultiplied rgb, alpha = 1 - transmittance), 2 this pass's back layer.
const char* kDeclarations = R"(
uniform sampler2D u_peel_depth;    // previous pass: (-nearest, farthest) window depth
uniform sampler2D u_peel_front;    // previous pass: front color
uniform sampler2D u_opaque_depth;
uniform int u_peel_pass;           // 0: the depth pass
layout(location = 1) out vec4 peel_front;
layout(location = 2) out vec4 peel_back;
)";

// Before lighting: fragments that are not on this pass's layers leave without shading.
const char* kBegin = R"(
    float peel_z = gl_FragCoord.z;
    ivec2 peel_px = ivec2(gl_FragCoord.xy);
    bool peel_hidden = peel_z >= texelFetch(u_opaque_depth, peel_px, 0).r;
    vec2 peel_range = texelFetch(u_peel_depth, peel_px, 0).xy;
    vec4 peel_prev = u_peel_pass == 0 ? vec4(0.0) : texelFetch(u_peel_front, peel_px, 0);
    float peel_near = -peel_range.x, peel_far = peel_range.y;
    peel_front = peel_prev;   // max blending: passing the front through keeps it
    peel_back = vec4(0.0);
    if (u_peel_pass == 0) {
        frag_color = peel_hidden ? vec4(-1.0) : vec4(-peel_z, peel_z, 0.0, 0.0);
        return;
    }
    if (peel_hidden || peel_z < peel_near || peel_z > peel_far) {  // peeled before, or behind the opaque image
        frag_color = vec4(-1.0);
        return;
    }
    if (peel_z > peel_near && peel_z < peel_far) {  // between this pass's layers: for a later pass
        frag_color = vec4(-peel_z, peel_z, 0.0, 0.0);
        return;
    }
)";

// After lighting: the fragment is the front (nearest) or the back (farthest) layer.
const char* kEnd = R"(
    vec4 peel_color = frag_color;
    frag_color = vec4(-1.0);
    if (peel_z == peel_near) {
        float peel_keep = 1.0 - peel_prev.a;
        peel_front = vec4(peel_prev.rgb + peel_color.rgb * peel_color.a * peel_keep, 1.0 - peel_keep * (1.0 - peel_color.a));
    } else {
        peel_back = peel_color;
    }
)";

const char* kCopy = R"(#version 330 core
uniform sampler2D u_tex0;
out vec4 frag_color;
void main() { frag_color = texelFetch(u_tex0, ivec2(gl_FragCoord.xy), 0); }
)";

// A pass's back layer, blended over the back accumulation; pixels without one count no sample.
const char* kBlendBack = R"(#version 330 core
uniform sampler2D u_tex0;
out vec4 frag_color;
void main() {
    vec4 c = texelFetch(u_tex0, ivec2(gl_FragCoord.xy), 0);
    if (c.a == 0.0) discard;
    frag_color = c;
}
)";

const char* kFinal = R"(#version 330 core
uniform sampler2D u_tex0;  // front
uniform sampler2D u_tex1;  // back over the opaque image
out vec4 frag_color;
void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec4 front = texelFetch(u_tex0, p, 0), back = texelFetch(u_tex1, p, 0);
    float t = 1.0 - front.a;
    frag_color = vec4(front.rgb + t * back.rgb, front.a + t * back.a);
}
)";

double option(const Frame& f, const char* name, double fallback) {
    auto it = f.options.find(name);
    return it == f.options.end() ? fallback : it->second;
}

}  // namespace

void DualDepthPeeling::register_modifier() {
    register_shader_modifier({"dual_depth_peel", "", "", "", kDeclarations, kBegin, kEnd, ""});
}

void DualDepthPeeling::draw_frame(Frame& f, std::vector<RenderObject>& sorted) {
    std::vector<RenderObject> layers = take_translucent(sorted);
    submit(f, sorted);  // the opaque objects, once
    if (layers.empty()) return;
    Backend& b = f.backend;
    int limit = int(std::clamp(option(f, "passes", 0.0), 0.0, double(kMaxPasses)));
    if (limit == 0) limit = kMaxPasses;
    bool query = option(f, "occlusion_query", 1.0) != 0.0;

    b.resolve(f.target, f.x, f.y, f.width, f.height);
    TextureHandle opaque_color = b.target_color(f.target), opaque_depth = b.target_depth(f.target);
    const std::vector<TextureFormat> peel_formats = {TextureFormat::RG32F, TextureFormat::RGBA16F, TextureFormat::RGBA16F};
    TargetHandle peel[2] = {pass_target(b, "ddp.peel0", f.target_width, f.target_height, peel_formats),
                            pass_target(b, "ddp.peel1", f.target_width, f.target_height, peel_formats)};
    TargetHandle back = pass_target(b, "ddp.back", f.target_width, f.target_height, {TextureFormat::RGBA16F});

    for (RenderObject& ro : layers) {
        make_layer(ro, "dual_depth_peel", BlendFunc::Max, f.shaders, 4);
        ro.int_uniforms["u_peel_depth"] = kUnitDepth;
        ro.int_uniforms["u_peel_front"] = kUnitFront;
        ro.int_uniforms["u_opaque_depth"] = kUnitOpaqueDepth;
    }
    auto peel_pass = [&](int pass, TargetHandle into, TargetHandle from) {
        b.bind_target(into, f.x, f.y, f.width, f.height);
        b.clear_attachments({{-1, -1, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}});
        for (RenderObject& ro : layers) {
            ro.textures[kUnitDepth] = pass ? b.pass_texture(from, 0) : opaque_depth;  // not read in the depth pass
            ro.textures[kUnitFront] = pass ? b.pass_texture(from, 1) : opaque_depth;
            ro.textures[kUnitOpaqueDepth] = opaque_depth;
            ro.int_uniforms["u_peel_pass"] = pass;
        }
        submit(f, layers);
    };

    b.bind_target(back, f.x, f.y, f.width, f.height);
    b.draw_fullscreen(fullscreen_program(f.backend, f.shaders, "ddp.copy", kCopy, 1), {opaque_color});
    peel_pass(0, peel[0], peel[1]);
    int pass = 1;
    for (;; ++pass) {
        TargetHandle into = peel[pass % 2], from = peel[(pass + 1) % 2];
        peel_pass(pass, into, from);
        b.bind_target(back, f.x, f.y, f.width, f.height);
        if (query) b.begin_samples_query();
        b.draw_fullscreen_blended(fullscreen_program(f.backend, f.shaders, "ddp.blend_back", kBlendBack, 1), {b.pass_texture(into, 2)}, BlendFunc::Alpha);
        uint64_t samples = query ? b.end_samples_query() : 1;
        if (samples == 0 || pass >= limit) break;
    }
    f.stats.passes = uint64_t(pass);
    b.bind_target(f.target, f.x, f.y, f.width, f.height);
    b.draw_fullscreen(fullscreen_program(f.backend, f.shaders, "ddp.final", kFinal, 2), {b.pass_texture(peel[pass % 2], 1), b.pass_texture(back, 0)});
}

}  // namespace of::transparency
