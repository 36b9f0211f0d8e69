#pragma once
// Backend: the GPU interface render objects are drawn through. The GL
// backend (gl_backend.cpp, loaded lazily so importing the package loads no
// GL) and the mock backend (tests without a context) implement it.
// Handles are typed; raw GL names only leave through gl_name() for
// post-processors written with moderngl.
#include <cstdint>
#include <string>
#include <vector>

#include "openflipper/scenegraph/render_object.h"

namespace of {

struct TargetHandle {
    uint32_t id = 0;
    bool valid() const { return id != 0; }
};

// Formats of offscreen pass attachments (dual depth peeling, weighted OIT).
enum class TextureFormat : uint8_t { RGBA8, RGBA16F, RGBA32F, RG32F, R32F };

struct BackendStats {
    uint64_t draw_calls = 0;
    uint64_t program_binds = 0;      // program switches
    uint64_t state_changes = 0;      // RenderState applications that changed something
    uint64_t texture_binds = 0;
    uint64_t programs_compiled = 0;
    uint64_t bytes_uploaded = 0;
};

// GL state queried before/after a frame; equal snapshots mean nothing leaked.
struct StateSnapshot {
    std::vector<double> values;
    std::vector<std::string> names;
    bool operator==(const StateSnapshot& o) const { return values == o.values; }
    std::string diff(const StateSnapshot& o) const;  // "name: a != b; ..."
};

class Backend {
public:
    virtual ~Backend() = default;
    virtual std::string description() const = 0;  // "mock", "OpenGL 4.5 (Core Profile) Mesa ... llvmpipe"
    virtual int gl_version() const = 0;            // 45 for 4.5
    virtual int max_viewport_dim() const = 0;
    virtual void make_current() {}

    // Buffers: upload replaces the whole content (resizing) or writes at offset.
    virtual BufferHandle create_buffer() = 0;
    virtual void upload(BufferHandle b, const void* data, size_t bytes) = 0;
    virtual void upload_sub(BufferHandle b, size_t offset, const void* data, size_t bytes) = 0;
    virtual void destroy_buffer(BufferHandle b) = 0;

    // Textures: RGBA8 with rows top first; sampled with (0, 0) at the image's bottom-left
    // (the OBJ/OpenGL convention), mipmapped, repeating.
    virtual TextureHandle create_texture(int width, int height, const uint8_t* rgba) = 0;
    virtual void destroy_texture(TextureHandle t) = 0;

    // Programs: throws std::runtime_error with the compiler log on failure.
    virtual ProgramHandle create_program(const std::string& vertex, const std::string& fragment) = 0;
    virtual void use_program(ProgramHandle p) = 0;
    virtual void set_uniform(const char* name, const float* v, int components, int count = 1) = 0;  // 1, 3, 4 or 16 (mat4)
    virtual void set_uniform_int(const char* name, int v) = 0;

    virtual void apply_state(const RenderState& s) = 0;
    virtual void draw(const RenderObject& ro) = 0;  // binds attributes, index and storage buffers, textures; draws

    // Frame: save every state the renderer touches, restore it at the end.
    virtual StateSnapshot query_state() = 0;
    virtual void save_state() = 0;
    virtual void restore_state() = 0;

    // Targets: color RGBA8 + depth, optional multisampling (resolved on read).
    virtual TargetHandle create_target(int width, int height, int samples) = 0;
    virtual void destroy_target(TargetHandle t) = 0;
    virtual void bind_target(TargetHandle t, int x, int y, int w, int h) = 0;  // viewport in top-left pixels
    virtual void clear(const Vec4f& color) = 0;                                 // inside the bound viewport
    virtual void resolve(TargetHandle t, int x, int y, int w, int h) = 0;       // MSAA -> textures, one viewport (top-left pixels)
    // Read-backs into caller memory (w*h*4 bytes / w*h floats), rows top first.
    virtual void read_color(TargetHandle t, uint8_t* out) = 0;                  // RGBA
    virtual void read_depth(TargetHandle t, float* out) = 0;
    // Post-processing: copies the resolved color/depth into input textures and binds the output for drawing.
    virtual void begin_post(TargetHandle t, int x, int y, int w, int h, TextureHandle& color_in, TextureHandle& depth_in) = 0;
    virtual void draw_fullscreen(ProgramHandle p, const std::vector<TextureHandle>& textures) = 0;
    // The same with blending on (BlendFunc as in RenderState), into the bound target.
    virtual void draw_fullscreen_blended(ProgramHandle p, const std::vector<TextureHandle>& textures, BlendFunc blend) = 0;

    // Offscreen passes of multi-pass renderers. A pass target holds only color
    // attachments (no depth), each a texture sampled with texelFetch; bind_target
    // binds it like a view's target (every attachment drawn into).
    virtual TargetHandle create_pass_target(int width, int height, const std::vector<TextureFormat>& attachments) = 0;
    virtual TextureHandle pass_texture(TargetHandle t, int attachment) = 0;
    // A view target's resolved color and depth textures (after resolve()).
    virtual TextureHandle target_color(TargetHandle t) = 0;
    virtual TextureHandle target_depth(TargetHandle t) = 0;
    virtual void clear_attachments(const std::vector<Vec4f>& values) = 0;  // attachment i of the bound target, inside its viewport
    // Samples that pass between begin and end (an occlusion query; end waits for the result).
    virtual void begin_samples_query() = 0;
    virtual uint64_t end_samples_query() = 0;
    virtual uint32_t gl_name(TextureHandle t) const = 0;
    virtual uint32_t gl_framebuffer(TargetHandle t) const = 0;  // the resolved (output) framebuffer

    BackendStats& stats() { return stats_; }

protected:
    BackendStats stats_;
};

}  // namespace of
