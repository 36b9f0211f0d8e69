#pragma once
// Shader generator: GLSL templates with markers, filled from a ShaderDesc
// and named shader modifiers. Markers, in both stages:
//   //@DECLARATIONS   extra inputs, outputs, uniforms
//   //@VERTEX_BEGIN   //@VERTEX_END      (vertex stage: pos in object space / after gl_Position)
//   //@FRAGMENT_BEGIN //@FRAGMENT_END    (fragment stage: before lighting / on frag_color)
//   //@LIGHTING       replaces the Blinn-Phong loop when a modifier sets it
// Standard uniforms, declared here and set by the renderer base:
//   u_model u_view u_modelview u_projection u_normal_matrix, u_base_color u_specular
//   u_line_color u_selection_color u_ambient u_shininess u_point_size,
//   u_transparency (1 - Material::opacity: multiplies the color's alpha),
//   u_num_lights u_light_dir[8] u_light_color[8] (eye space, towards the light),
//   u_viewport_px (vec2: the drawn viewport's size in pixels).
// Built-in modifiers: "line_fade" (ObjectNode::fade_lines; uniform vec4
// u_line_fade: edge length in object units, pixels at which lines are opaque).
// NUM_LIGHTS (a #define, ShaderDesc::lights) is the loop bound the lighting
// code uses: llvmpipe runs a constant-bound loop much faster than a uniform one.
#include <string>
#include <vector>

#include "openflipper/scenegraph/render_object.h"

namespace of {

constexpr int kMaxLights = 8;

struct ShaderModifier {
    std::string name;
    std::string vertex_declarations, vertex_begin, vertex_end;
    std::string fragment_declarations, fragment_begin, fragment_end;
    std::string lighting;  // non-empty: replaces the default lighting code
};

// Registers (or replaces) a modifier; ShaderDesc::modifiers name them.
void register_shader_modifier(ShaderModifier m);
const ShaderModifier* find_shader_modifier(const std::string& name);

struct ShaderSources {
    std::string vertex, fragment;
};

// Throws InvalidInput for an unknown shading or modifier name.
ShaderSources generate_shader(const ShaderDesc& desc);
const std::vector<std::string>& shading_names();

}  // namespace of
