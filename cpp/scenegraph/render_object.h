#pragma once
// RenderObject: what a node emits through the advanced interface. Plain
// data with typed handles (no GL names), so queues, sorting and state
// handling work with any backend, the mock one included.
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace of {

class DataObject;

struct BufferHandle {
    uint32_t id = 0;
    bool valid() const { return id != 0; }
};
struct ProgramHandle {
    uint32_t id = 0;
    bool valid() const { return id != 0; }
};
struct TextureHandle {
    uint32_t id = 0;
    bool valid() const { return id != 0; }
};

using Mat4f = std::array<float, 16>;  // column-major
using Vec4f = std::array<float, 4>;

enum class Primitive : uint8_t { Points, Lines, Triangles };

struct VertexAttrib {
    int location = 0;         // 0 position, 1 normal, 2 color
    BufferHandle buffer;
    int components = 3;
    bool normalized_ubyte = false;  // else float
};

// What the shader generator builds a program from; equal descriptions share a program.
struct ShaderDesc {
    std::string shading = "blinn_phong";  // blinn_phong, flat, unlit, normals, depth, background
    bool vertex_colors = false;
    bool face_data = false;               // per-triangle color/selection from a storage buffer
    bool face_colors = false;
    bool selection = false;
    bool points = false;                  // round point sprites
    bool textured = false;                // texture unit 0 at the vertex texture coordinates (attribute 3)
    int lights = 0;                       // set by the renderer: a constant loop bound shades ~20% faster on llvmpipe
    std::vector<std::string> modifiers;   // registered ShaderModifier names
    std::string key() const;
    bool operator==(const ShaderDesc& o) const { return key() == o.key(); }
};

struct Material {
    Vec4f base_color{0.75f, 0.75f, 0.78f, 1.0f};
    Vec4f specular{0.3f, 0.3f, 0.3f, 1.0f};
    Vec4f line_color{0.05f, 0.05f, 0.1f, 1.0f};
    Vec4f selection_color{1.0f, 0.1f, 0.1f, 1.0f};
    float ambient = 0.15f;
    float shininess = 32.0f;
    float opacity = 1.0f;  // multiplies the fragment's alpha (u_opacity); below 1 the object is translucent
    float line_width = 1.0f;         // of the object's wireframe lines, pixels
    bool line_color_set = false;     // line_color is the object's own: its lines use it in every mode
};

enum class DepthFunc : uint8_t { Less, LessEqual, Always };
// With blend on: Alpha is src-alpha over; Add sums (ONE, ONE) on every attachment (splat accumulation); Max keeps the per-channel maximum on
// every attachment (dual depth peeling); WeightedOit adds attachment 0
// (ONE, ONE) and multiplies attachment 1 by 1 - src (McGuire & Bavoil 2013).
enum class BlendFunc : uint8_t { Alpha, Max, WeightedOit, Add };

struct RenderState {
    bool depth_test = true;
    bool depth_write = true;
    DepthFunc depth_func = DepthFunc::Less;
    bool blend = false;
    BlendFunc blend_func = BlendFunc::Alpha;
    bool cull_back = false;
    bool polygon_offset = false;
    float offset_factor = 1.0f, offset_units = 1.0f;
    float line_width = 1.0f;
    float point_size = 4.0f;
    bool color_write = true;
    bool operator==(const RenderState&) const = default;
};

enum class Layer : uint8_t { Background = 0, Scene = 1, Overlay = 2 };

struct RenderObject {
    std::string debug_name;
    int64_t object_id = -1;        // id of the DataObject drawn (picking); -1 for helpers such as boxes and axes
    const DataObject* source = nullptr;  // the object drawn (its node holds it through the frame), for renderers deriving data from it
    Primitive primitive = Primitive::Triangles;
    std::vector<VertexAttrib> attribs;
    BufferHandle index_buffer;     // uint32 indices; invalid: draw arrays
    uint32_t first = 0, count = 0;
    BufferHandle face_data;        // storage buffer (binding 0): per-triangle RGBA8 color
    BufferHandle face_selection;   // storage buffer (binding 1): per-triangle selection byte, 4 per uint32
    ShaderDesc shader;
    ProgramHandle program;         // resolved by the renderer through the shader cache
    Material material;
    RenderState state;
    Layer layer = Layer::Scene;
    bool translucent = false;
    uint16_t priority = 0;          // within a layer, lower draws first
    Mat4f model{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    Mat4f view{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    Mat4f projection{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    std::map<std::string, Vec4f> uniforms;  // extra vec4 uniforms
    std::map<std::string, int> int_uniforms;  // extra int uniforms (samplers: their texture unit)
    std::vector<TextureHandle> textures;    // bound to units 0..n-1
    float view_depth = 0;                    // for translucent back-to-front order
    uint64_t sort_key = 0;
};

}  // namespace of
