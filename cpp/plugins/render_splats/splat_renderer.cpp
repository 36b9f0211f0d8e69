#include "splat_renderer.h"

#include <glm/glm.hpp>

#include <cmath>
#include <string>

#include "openflipper/core/errors.h"
#include "openflipper/render/pass_targets.h"
#include "openflipper/render/shader_gen.h"
#include "openflipper/types/point_cloud.h"
#include "openflipper/types/point_cloud_radii.h"

namespace of::splats {

namespace {

constexpr int kRadiusLocation = 4;  // attribute location of the per-point radius
constexpr int kUnitVisibility = 1;  // texture unit of the visibility depth (unit 0: the object's own texture)

const char* kVertexDeclarations = R"(
layout(location = 4) in float a_radius;
uniform vec4 u_splat_viewport;  // the viewport: x, y (GL, bottom-left), width, height in pixels
uniform vec4 u_splat_params;    // depth offset (radii), radius scale
out float v_splat_radius;       // eye units
out vec3 v_splat_facing;        // towards the eye: the disc of a point without a normal
)";

// The sprite bounds the image of the sphere around the disc, with room for the
// widening of images away from the view axis.
const char* kVertexEnd = R"(
    float splat_scale = max(length(u_modelview[0].xyz), max(length(u_modelview[1].xyz), length(u_modelview[2].xyz)));
    v_splat_radius = a_radius * u_splat_params.y * splat_scale;
    v_splat_facing = u_projection[3][3] > 0.5 ? vec3(0.0, 0.0, 1.0) : normalize(-eye.xyz);
    float splat_px = 2.0 * v_splat_radius * max(abs(u_projection[0][0]) * u_splat_viewport.z, abs(u_projection[1][1]) * u_splat_viewport.w) * 0.5 /
                     max(abs(gl_Position.w), 1e-20);
    gl_PointSize = max(splat_px * 1.5 + 2.0, 1.0);
)";

const char* kFragmentDeclarations = R"(
uniform mat4 u_projection;
uniform vec4 u_splat_viewport;
uniform vec4 u_splat_params;
uniform vec4 u_splat_inv_proj0, u_splat_inv_proj1, u_splat_inv_proj2, u_splat_inv_proj3;  // the inverse projection's columns
uniform int u_splat_pass;          // 0 visibility, 1 attributes
uniform sampler2D u_splat_depth;   // pass 1: the visibility pass's depth
in float v_splat_radius;
in vec3 v_splat_facing;
layout(location = 1) out vec4 splat_depth;  // pass 1: window depth * weight
)";

// Before lighting: the pixel's ray onto the disc; outside it, or behind the
// visible surface, the fragment leaves. Points without normals get a sphere's.
const char* kFragmentBegin = R"(
    if (!(v_splat_radius > 0.0)) discard;
    mat4 splat_inv = mat4(u_splat_inv_proj0, u_splat_inv_proj1, u_splat_inv_proj2, u_splat_inv_proj3);
    vec2 splat_ndc = (gl_FragCoord.xy - u_splat_viewport.xy) / u_splat_viewport.zw * 2.0 - 1.0;
    vec4 splat_a = splat_inv * vec4(splat_ndc, -1.0, 1.0), splat_b = splat_inv * vec4(splat_ndc, 1.0, 1.0);
    vec3 splat_o = splat_a.xyz / splat_a.w, splat_d = normalize(splat_b.xyz / splat_b.w - splat_o);
    bool splat_oriented = dot(v_normal_eye, v_normal_eye) > 1e-20;
    vec3 splat_n = splat_oriented ? normalize(v_normal_eye) : v_splat_facing;
    float splat_denom = dot(splat_d, splat_n);
    if (abs(splat_denom) < 1e-6) discard;
    vec3 splat_q = splat_o + (dot(v_pos_eye - splat_o, splat_n) / splat_denom) * splat_d;
    vec3 splat_s = (splat_q - v_pos_eye) / v_splat_radius;
    float splat_r2 = dot(splat_s, splat_s);
    if (splat_r2 > 1.0) discard;
    vec3 splat_p = u_splat_pass == 0 ? splat_q + splat_d * (u_splat_params.x * v_splat_radius) : splat_q;
    vec4 splat_clip = u_projection * vec4(splat_p, 1.0);
    float splat_z = splat_clip.z / splat_clip.w * 0.5 + 0.5;
    gl_FragDepth = splat_z;
    if (u_splat_pass == 0) {
        frag_color = vec4(0.0);
        return;
    }
    if (splat_z > texelFetch(u_splat_depth, ivec2(gl_FragCoord.xy), 0).r) discard;
    float splat_w = exp(-2.0 * splat_r2);
    if (!splat_oriented) n = normalize(splat_s + splat_n * sqrt(max(1.0 - splat_r2, 0.0)));
)";

const char* kFragmentEnd = R"(
    splat_depth = vec4(splat_z * splat_w);
    frag_color = vec4(frag_color.rgb * splat_w, splat_w);
)";

// The weighted sums divided by the weight; pixels no splat reached keep what is there.
const char* kNormalize = R"(#version 330 core
uniform sampler2D u_tex0;  // sum of w * lit rgb, sum of w
uniform sampler2D u_tex1;  // sum of w * window depth
out vec4 frag_color;
void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec4 sum = texelFetch(u_tex0, p, 0);
    if (sum.a <= 0.0) discard;
    frag_color = vec4(sum.rgb / sum.a, 1.0);
    gl_FragDepth = clamp(texelFetch(u_tex1, p, 0).r / sum.a, 0.0, 1.0);
}
)";

double option(const Frame& f, const char* name, double fallback) {
    auto it = f.options.find(name);
    return it == f.options.end() ? fallback : it->second;
}

struct Options {
    int k;
    float radius_scale, depth_offset;
};

Options parse_options(const Frame& f) {
    double k = option(f, "k", 8), scale = option(f, "radius_scale", 1), offset = option(f, "depth_offset", 0.5);
    if (!(k >= 1 && k <= 64 && k == std::floor(k)))
        throw InvalidInput("renderer 'splats': option k must be a whole number in [1, 64], got " + std::to_string(k));
    if (!(scale > 0 && std::isfinite(scale))) throw InvalidInput("renderer 'splats': option radius_scale must be > 0, got " + std::to_string(scale));
    if (!(offset >= 0 && std::isfinite(offset)))
        throw InvalidInput("renderer 'splats': option depth_offset must be >= 0, got " + std::to_string(offset));
    return {int(k), float(scale), float(offset)};
}

bool is_splat(const RenderObject& ro) {
    return ro.primitive == Primitive::Points && ro.source && as_point_cloud(ro.source) && ro.layer == Layer::Scene && ro.state.color_write &&
           ro.count != 0;
}

// The cloud's radii, or its k-nearest-neighbour estimate.
std::vector<float> radii_of(const DataObject& obj, int k) {
    const PointCloudObject& pc = *as_point_cloud(&obj);
    if (pc.has_radii()) return pc.radii();
    if (pc.size() < 2) return std::vector<float>(pc.size(), 0.0f);
    return estimate_point_radii(pc.positions().data(), pc.size(), k);
}

}  // namespace

void SplatRenderer::register_modifier() {
    register_shader_modifier({"splat", kVertexDeclarations, "", kVertexEnd, kFragmentDeclarations, kFragmentBegin, kFragmentEnd, ""});
}

void SplatRenderer::draw_frame(Frame& f, std::vector<RenderObject>& sorted) {
    Options opt = parse_options(f);
    std::vector<RenderObject> splats, others;
    for (RenderObject& ro : sorted) {
        if (is_splat(ro)) splats.push_back(std::move(ro));
        else others.push_back(std::move(ro));
    }
    submit(f, others);
    if (splats.empty()) return;
    Backend& b = f.backend;

    glm::dmat4 proj;
    Mat4 p = f.camera.projection_matrix();
    for (int i = 0; i < 16; ++i) proj[i / 4][i % 4] = p[size_t(i)];
    glm::dmat4 inv = glm::inverse(proj);
    Vec4f viewport{float(f.x), float(f.target_height - f.y - f.height), float(f.width), float(f.height)};
    for (RenderObject& ro : splats) {
        const DataObject& obj = *ro.source;
        uint64_t tag = as_point_cloud(&obj)->has_radii() ? ~0ull : uint64_t(opt.k);
        BufferHandle radii = f.buffers.derived(obj, "splat_radii", tag, [k = opt.k](const DataObject& o) { return radii_of(o, k); });
        ro.attribs.push_back({kRadiusLocation, radii, 1, false});
        ro.shader.modifiers.push_back("splat");
        ro.program = f.shaders.get(ro.shader);
        ro.uniforms["u_splat_viewport"] = viewport;
        ro.uniforms["u_splat_params"] = {opt.depth_offset, opt.radius_scale, 0, 0};
        for (int c = 0; c < 4; ++c)
            ro.uniforms["u_splat_inv_proj" + std::to_string(c)] = {float(inv[c][0]), float(inv[c][1]), float(inv[c][2]), float(inv[c][3])};
        ro.int_uniforms["u_splat_depth"] = kUnitVisibility;
        ro.textures.resize(kUnitVisibility + 1);
        ro.state.cull_back = false;
        ro.state.blend = false;
        ro.state.depth_test = true;
        ro.state.depth_write = true;
        ro.state.depth_func = DepthFunc::Less;
        ro.state.color_write = false;
        ro.int_uniforms["u_splat_pass"] = 0;
    }
    submit(f, splats);  // visibility: the offset depth of the nearest discs

    b.resolve(f.target, f.x, f.y, f.width, f.height);
    TextureHandle visibility = b.target_depth(f.target);
    TargetHandle sums = pass_target(b, "splats.sums", f.target_width, f.target_height, {TextureFormat::RGBA32F, TextureFormat::R32F});
    b.bind_target(sums, f.x, f.y, f.width, f.height);
    b.clear_attachments({{0, 0, 0, 0}, {0, 0, 0, 0}});
    for (RenderObject& ro : splats) {
        ro.textures[kUnitVisibility] = visibility;
        ro.state.color_write = true;
        ro.state.depth_test = false;
        ro.state.depth_write = false;
        ro.state.blend = true;
        ro.state.blend_func = BlendFunc::Add;
        ro.int_uniforms["u_splat_pass"] = 1;
    }
    submit(f, splats);  // attributes: weighted sums of the discs near the visible surface

    b.bind_target(f.target, f.x, f.y, f.width, f.height);
    RenderObject normalize;
    normalize.debug_name = "splats:normalize";
    normalize.count = 3;  // the full-screen triangle of kFullscreenVertex
    normalize.program = f.shaders.get_custom("splats.normalize", kFullscreenVertex, kNormalize);
    normalize.textures = {b.pass_texture(sums, 0), b.pass_texture(sums, 1)};
    normalize.int_uniforms = {{"u_tex0", 0}, {"u_tex1", 1}};
    normalize.state.depth_func = DepthFunc::Always;  // the exact depth replaces the offset one
    normalize.state.cull_back = false;
    submit(f, {normalize});
    f.stats.passes = 2;
}

}  // namespace of::splats
