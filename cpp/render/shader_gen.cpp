#include "openflipper/render/shader_gen.h"

#include <algorithm>
#include <map>
#include <mutex>
#include <string>

#include "openflipper/core/errors.h"

namespace of {
namespace {

const char* kVertexTemplate = R"(
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_color;
#if HAVE_TEXTURE
layout(location = 3) in vec2 a_texcoord;
out vec2 v_texcoord;
#endif
uniform mat4 u_model;
uniform mat4 u_view;
uniform mat4 u_modelview;  // u_view * u_model, once per object on the CPU instead of per vertex
uniform mat4 u_projection;
uniform mat3 u_normal_matrix;
uniform vec4 u_base_color;
uniform float u_point_size;
uniform vec2 u_viewport_px;
out vec3 v_pos_eye;
out vec3 v_normal_eye;
#if HAVE_VERTEX_COLORS
out vec4 v_color;  // only when colors vary: every varying costs interpolation per fragment
#endif
//@DECLARATIONS
void main() {
    vec4 pos = vec4(a_position, 1.0);
    vec3 normal = a_normal;
    //@VERTEX_BEGIN
    vec4 eye = u_modelview * pos;
    v_pos_eye = eye.xyz;
    v_normal_eye = u_normal_matrix * normal;
#if HAVE_VERTEX_COLORS
    v_color = a_color;
#endif
#if HAVE_TEXTURE
    v_texcoord = a_texcoord;
#endif
    gl_Position = u_projection * eye;
    gl_PointSize = u_point_size;
    //@VERTEX_END
}
)";

const char* kFragmentTemplate = R"(
in vec3 v_pos_eye;
in vec3 v_normal_eye;
#if HAVE_VERTEX_COLORS
in vec4 v_color;
#endif
layout(location = 0) out vec4 frag_color;  // further outputs (multi-pass renderers' modifiers) take 1, 2, ...
uniform vec4 u_base_color;
uniform float u_transparency;  // 1 - the object's opacity (0 unless set: opaque)
#if HAVE_TEXTURE
in vec2 v_texcoord;
uniform sampler2D u_texture0;  // unit 0
#endif
uniform vec4 u_specular;
uniform vec4 u_selection_color;
uniform float u_ambient;
uniform float u_shininess;
uniform int u_num_lights;
uniform vec4 u_light_dir[8];
uniform vec4 u_light_color[8];
#if HAVE_FACE_DATA
layout(std430, binding = 0) readonly buffer FaceColors { uint face_color[]; };
layout(std430, binding = 1) readonly buffer FaceSelection { uint face_selected[]; };
#endif
//@DECLARATIONS
void main() {
#if HAVE_VERTEX_COLORS
    vec4 color = v_color;
#else
    vec4 color = u_base_color;
#endif
#if HAVE_TEXTURE && HAVE_VERTEX_COLORS
    color *= texture(u_texture0, v_texcoord);
#elif HAVE_TEXTURE
    color = texture(u_texture0, v_texcoord);  // the texture replaces the base color
#endif
#if HAVE_POINTS
    vec2 pc = gl_PointCoord * 2.0 - 1.0;
    if (dot(pc, pc) > 1.0) discard;
#endif
#if HAVE_FACE_COLORS
    color = unpackUnorm4x8(face_color[gl_PrimitiveID]);
#endif
    color.a *= 1.0 - u_transparency;
    vec3 n = SHADING_FLAT ? normalize(cross(dFdx(v_pos_eye), dFdy(v_pos_eye))) : normalize(v_normal_eye);
    if (!SHADING_FLAT && !gl_FrontFacing) n = -n;
    vec3 view_dir = normalize(-v_pos_eye);
#if HAVE_POINTS
    // Points lit without normals (attribute 1 unbound reads zero) are shaded as spheres; with normals, two-sided.
    if (dot(v_normal_eye, v_normal_eye) < 1e-20) n = vec3(pc.x, -pc.y, sqrt(max(1.0 - dot(pc, pc), 0.0)));
    else if (dot(n, view_dir) < 0.0) n = -n;
#endif
    //@FRAGMENT_BEGIN
    vec3 lit = color.rgb * u_ambient;
    //@LIGHTING
#if HAVE_SELECTION
    uint sel = (face_selected[gl_PrimitiveID >> 2] >> (uint(gl_PrimitiveID & 3) * 8u)) & 0xffu;
    if (sel != 0u) lit = mix(lit, u_selection_color.rgb, 0.75);
#endif
    frag_color = vec4(lit, color.a);
    //@FRAGMENT_END
}
)";

const char* kBlinnPhong = R"(
    for (int i = 0; i < NUM_LIGHTS; ++i) {
        vec3 l = normalize(u_light_dir[i].xyz);
        float diffuse = max(dot(n, l), 0.0);
        vec3 h = normalize(l + view_dir);
        float spec = diffuse > 0.0 ? pow(max(dot(n, h), 0.0), u_shininess) : 0.0;
        lit += u_light_color[i].rgb * (color.rgb * diffuse + u_specular.rgb * spec);
    }
)";

const std::map<std::string, std::string>& shading_lighting() {
    static const std::map<std::string, std::string> m = {
        {"blinn_phong", kBlinnPhong},
        {"flat", kBlinnPhong},
        {"unlit", "    lit = color.rgb;\n"},
        {"normals", "    lit = n * 0.5 + 0.5;\n"},
        {"depth", "    lit = vec3(gl_FragCoord.z);\n"},
    };
    return m;
}

std::mutex& registry_mutex() {
    static std::mutex m;
    return m;
}
// Lines' alpha times their edges' screen length over u_line_fade.y pixels: the edge length (u_line_fade.x,
// object units, scaled by the model-view's mean axis length) in pixels at this vertex's depth (w).
const char* kLineFadeVertexDeclarations = "uniform vec4 u_line_fade;\nout float v_line_fade;\n";
const char* kLineFadeVertexEnd = R"(
    float eye_length = u_line_fade.x * (length(u_modelview[0].xyz) + length(u_modelview[1].xyz) + length(u_modelview[2].xyz)) / 3.0;
    float pixels = eye_length * u_projection[1][1] * 0.5 * u_viewport_px.y / max(gl_Position.w, 1e-6);
    v_line_fade = clamp(pixels / u_line_fade.y, 1.0 / 64.0, 1.0);
)";
const char* kLineFadeFragmentDeclarations = "in float v_line_fade;\n";
const char* kLineFadeFragmentEnd = "    frag_color.a *= v_line_fade;\n";

std::map<std::string, ShaderModifier>& registry() {
    static auto* r = new std::map<std::string, ShaderModifier>{  // leaked: used until the last plug-in unloads
        {"line_fade", {"line_fade", kLineFadeVertexDeclarations, "", kLineFadeVertexEnd, kLineFadeFragmentDeclarations, "",
                       kLineFadeFragmentEnd, ""}}};
    return *r;
}

void replace_marker(std::string& src, const std::string& marker, const std::string& code, bool replace_next_block = false) {
    size_t at = src.find(marker);
    if (at == std::string::npos) return;
    size_t end = at + marker.size();
    if (replace_next_block) {  // the lighting marker is followed by the default code; insert instead of it
        src.insert(end, "\n" + code);
        return;
    }
    src.insert(end, "\n" + code);
}

}  // namespace

void register_shader_modifier(ShaderModifier m) {
    std::lock_guard<std::mutex> lock(registry_mutex());
    registry()[m.name] = std::move(m);
}

const ShaderModifier* find_shader_modifier(const std::string& name) {
    std::lock_guard<std::mutex> lock(registry_mutex());
    auto it = registry().find(name);
    return it == registry().end() ? nullptr : &it->second;
}

const std::vector<std::string>& shading_names() {
    static const std::vector<std::string> n = [] {
        std::vector<std::string> v;
        for (auto& [k, x] : shading_lighting()) v.push_back(k);
        return v;
    }();
    return n;
}

ShaderSources generate_shader(const ShaderDesc& d) {
    auto it = shading_lighting().find(d.shading);
    if (it == shading_lighting().end()) {
        std::string valid;
        for (auto& n : shading_names()) valid += (valid.empty() ? "" : ", ") + n;
        throw InvalidInput("unknown shading '" + d.shading + "' (valid: " + valid + ")");
    }
    bool face_data = d.face_data && (d.face_colors || d.selection);
    std::string version = face_data ? "#version 430 core\n" : "#version 330 core\n";
    std::string defs;
    defs += std::string("#define HAVE_VERTEX_COLORS ") + (d.vertex_colors ? "1" : "0") + "\n";
    defs += std::string("#define HAVE_FACE_DATA ") + (face_data ? "1" : "0") + "\n";
    defs += std::string("#define HAVE_FACE_COLORS ") + (face_data && d.face_colors ? "1" : "0") + "\n";
    defs += std::string("#define HAVE_SELECTION ") + (face_data && d.selection ? "1" : "0") + "\n";
    defs += std::string("#define HAVE_POINTS ") + (d.points ? "1" : "0") + "\n";
    defs += std::string("#define HAVE_TEXTURE ") + (d.textured ? "1" : "0") + "\n";
    defs += "#define NUM_LIGHTS " + std::to_string(std::clamp(d.lights, 0, kMaxLights)) + "\n";
    defs += std::string("#define SHADING_FLAT ") + (d.shading == "flat" ? "true" : "false") + "\n";
    ShaderSources s{version + defs + kVertexTemplate, version + defs + kFragmentTemplate};
    std::string lighting = it->second;
    for (const std::string& name : d.modifiers) {
        const ShaderModifier* m = find_shader_modifier(name);
        if (!m) throw InvalidInput("unknown shader modifier '" + name + "'");
        replace_marker(s.vertex, "//@DECLARATIONS", m->vertex_declarations);
        replace_marker(s.vertex, "//@VERTEX_BEGIN", m->vertex_begin);
        replace_marker(s.vertex, "//@VERTEX_END", m->vertex_end);
        replace_marker(s.fragment, "//@DECLARATIONS", m->fragment_declarations);
        replace_marker(s.fragment, "//@FRAGMENT_BEGIN", m->fragment_begin);
        replace_marker(s.fragment, "//@FRAGMENT_END", m->fragment_end);
        if (!m->lighting.empty()) lighting = m->lighting;
    }
    replace_marker(s.fragment, "//@LIGHTING", lighting, true);
    return s;
}

}  // namespace of
