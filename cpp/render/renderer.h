#pragma once
// Renderer base class, renderer and post-processor registries.
//
// Lifecycle of a renderer plug-in: init registers a factory under a name
// (register_renderer); per frame the view calls render(frame); the base
// class collects render objects from the scene graph, resolves programs
// through the shader cache, sorts by the 64-bit key, submits them and
// restores every GL state it touched. A standard renderer overrides only
// customize() (and maybe required_gl_version()).
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "openflipper/render/backend.h"
#include "openflipper/render/gpu_cache.h"
#include "openflipper/render/shader_cache.h"
#include "openflipper/scenegraph/camera.h"
#include "openflipper/scenegraph/node.h"

namespace of {

struct Light {
    Vec4f direction{0, 0, 1, 0};  // eye space, towards the light
    Vec4f color{1, 1, 1, 1};
};
std::vector<Light> default_lights();  // three lights fixed to the camera

enum class SortMode { Sorted, Unsorted };

struct FrameStats {
    uint64_t objects = 0, draw_calls = 0, program_switches = 0, state_changes = 0;
    uint64_t passes = 0;  // geometry passes over the translucent objects (multi-pass renderers; 0 for one pass)
    double collect_ms = 0, sort_ms = 0, submit_ms = 0;
};

struct Frame {
    Frame(Backend& b, ShaderCache& s, GpuCache& g, const BaseNode& r, const Camera& c, DrawMode m = DrawMode::Smooth,
          std::vector<Light> l = default_lights(), SortMode so = SortMode::Sorted, const FrameStats& st = {})
        : backend(b), shaders(s), buffers(g), root(r), camera(c), modes(m), lights(std::move(l)), sort(so), stats(st) {}
    Backend& backend;
    ShaderCache& shaders;
    GpuCache& buffers;
    const BaseNode& root;
    const Camera& camera;
    DrawMode modes = DrawMode::Smooth;
    std::vector<Light> lights = default_lights();
    SortMode sort = SortMode::Sorted;
    FrameStats stats;
    // Where the frame is drawn, for renderers of several passes (which resolve and sample it).
    TargetHandle target;
    int x = 0, y = 0, width = 0, height = 0;     // the viewport in the target, top-left pixels
    int target_width = 0, target_height = 0;
    std::map<std::string, double> options;      // the viewport's renderer options (Renderer::option_names)
};

class Renderer {
public:
    virtual ~Renderer() = default;
    virtual std::string name() const = 0;
    virtual int required_gl_version() const { return 43; }  // storage buffers for per-face data
    virtual std::vector<std::string> option_names() const { return {}; }  // what Frame::options may hold
    virtual void render(Frame& frame);

    // The steps, for renderers that rearrange them.
    std::vector<RenderObject> collect(Frame& frame, bool classic = false);
    static void sort(std::vector<RenderObject>& objects, SortMode mode);
    void submit(Frame& frame, const std::vector<RenderObject>& objects);

protected:
    virtual void customize(RenderObject&) {}  // e.g. replace the shading
    // Draws the sorted objects between save_state and restore_state; renderers of several passes replace it.
    virtual void draw_frame(Frame& frame, std::vector<RenderObject>& sorted) { submit(frame, sorted); }
};

// Post-processor: reads color + depth of one viewport, writes the output.
struct PostContext {
    Backend& backend;
    ShaderCache& shaders;
    TextureHandle color, depth;  // inputs (copies of the rendered viewport)
    TargetHandle target;          // output, bound with the viewport set
    int x, y, width, height;      // viewport in pixels (top-left origin)
    int gl_y;                     // the viewport's bottom row in GL coordinates (bottom-left origin)
    const Camera& camera;
};

class PostProcessor {
public:
    virtual ~PostProcessor() = default;
    virtual std::string name() const = 0;
    virtual void process(PostContext& ctx) = 0;
};

using RendererFactory = std::function<std::unique_ptr<Renderer>()>;
using PostProcessorFactory = std::function<std::unique_ptr<PostProcessor>()>;
void register_renderer(const std::string& name, RendererFactory f);
void register_post_processor(const std::string& name, PostProcessorFactory f);
void unregister_renderer(const std::string& name);  // the built-in "basic" stays
void unregister_post_processor(const std::string& name);
// The renderers offered: registered, and runnable on the render context once it exists.
std::vector<std::string> renderer_names();
// The render context's GL version (45 for 4.5) and description, called when it is made: every renderer
// registered, then or later, whose required_gl_version() is higher is refused: logged as an error with
// the reason, left out of renderer_names(), and create_renderer() throws that reason.
void set_context_gl(int gl_version, const std::string& description);
std::map<std::string, std::string> refused_renderers();  // name -> why
std::vector<std::string> post_processor_names();
// Throw InvalidInput listing the valid names (and why, for a refused renderer).
std::unique_ptr<Renderer> create_renderer(const std::string& name);
// Throws InvalidInput naming the renderer and its options for an option it does not take.
void check_renderer_options(const Renderer& r, const std::map<std::string, double>& options);
// Refuses (InvalidInput, also logged as an error) a renderer the backend's GL version cannot run.
void check_gl_version(const Renderer& r, const Backend& b);
std::unique_ptr<PostProcessor> create_post_processor(const std::string& name);

}  // namespace of
