#include "openflipper/render/renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>

#include "openflipper/core/errors.h"
#include "openflipper/core/plugin_interfaces.h"
#include "openflipper/core/logger.h"
#include "openflipper/render/basic_renderer.h"
#include "openflipper/render/shader_gen.h"
#include "openflipper/render/sort_key.h"

namespace of {

std::vector<Light> default_lights() {
    return {{{0.0f, 0.0f, 1.0f, 0}, {0.55f, 0.55f, 0.55f, 1}},
            {{0.6f, 0.7f, 0.4f, 0}, {0.30f, 0.30f, 0.30f, 1}},
            {{-0.7f, -0.2f, 0.5f, 0}, {0.20f, 0.20f, 0.22f, 1}}};
}

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

Mat4f to_float(const Mat4& m) {
    Mat4f r;
    for (int i = 0; i < 16; ++i) r[i] = float(m[i]);
    return r;
}

// Upper 3x3 inverse transpose of a column-major 4x4 (float).
std::array<float, 9> normal_matrix(const Mat4f& mv) {
    double a[9] = {mv[0], mv[1], mv[2], mv[4], mv[5], mv[6], mv[8], mv[9], mv[10]};  // column-major 3x3
    auto at = [&](int r, int c) { return a[c * 3 + r]; };
    double det = at(0, 0) * (at(1, 1) * at(2, 2) - at(1, 2) * at(2, 1)) - at(0, 1) * (at(1, 0) * at(2, 2) - at(1, 2) * at(2, 0)) +
                 at(0, 2) * (at(1, 0) * at(2, 1) - at(1, 1) * at(2, 0));
    if (std::abs(det) < 1e-30) det = 1;
    // inverse transpose = cofactor matrix / det
    std::array<float, 9> r{};
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col) {
            int r0 = (row + 1) % 3, r1 = (row + 2) % 3, c0 = (col + 1) % 3, c1 = (col + 2) % 3;
            double cof = at(r0, c0) * at(r1, c1) - at(r0, c1) * at(r1, c0);
            r[col * 3 + row] = float(cof / det);
        }
    return r;
}

Mat4f mul(const Mat4f& a, const Mat4f& b) {
    Mat4f r{};
    for (int c = 0; c < 4; ++c)
        for (int row = 0; row < 4; ++row) {
            float s = 0;
            for (int k = 0; k < 4; ++k) s += a[k * 4 + row] * b[c * 4 + k];
            r[c * 4 + row] = s;
        }
    return r;
}

// The program of ro's shader for this frame's lights (their count is compiled in).
ProgramHandle frame_program(Frame& f, RenderObject& ro) {
    ro.shader.lights = int(std::min<size_t>(f.lights.size(), kMaxLights));
    return f.shaders.get(ro.shader);
}

class Collector : public GeometrySink {
public:
    Collector(Frame& f, Renderer& r, bool immediate, std::vector<RenderObject>& out) : f_(f), r_(r), immediate_(immediate), out_(out) {}
    GpuGeometry geometry(const DataObject& obj) override { return f_.buffers.geometry(obj); }
    GpuGeometry lines(const void* key, const std::vector<float>& xyz, uint64_t version) override { return f_.buffers.lines(key, xyz, version); }
    TextureHandle texture(const TextureImage& image) override { return f_.buffers.texture(image); }
    void add(RenderObject ro) override {
        if (immediate_) {
            std::vector<RenderObject> one{std::move(ro)};
            one[0].view = to_float(f_.camera.view_matrix());
            one[0].projection = to_float(f_.camera.projection_matrix());
            one[0].program = frame_program(f_, one[0]);
            r_.submit(f_, one);
        } else {
            out_.push_back(std::move(ro));
        }
    }

private:
    Frame& f_;
    Renderer& r_;
    bool immediate_;
    std::vector<RenderObject>& out_;
};

struct Registry {
    std::mutex mutex;
    std::map<std::string, RendererFactory> renderers;  // offered
    std::map<std::string, std::pair<RendererFactory, std::string>> refused;  // the context cannot run them: factory, why
    std::map<std::string, PostProcessorFactory> post;
    int gl_version = 0;       // the render context's, once it exists
    std::string context;      // its description
};
Registry& registry() {
    static Registry* r = [] {
        auto* reg = new Registry;  // leaked: plug-ins unregister from their shutdown hooks during exit
        reg->renderers[kBasicRenderer] = [] { return make_basic_renderer(); };
        return reg;
    }();
    return *r;
}

std::string dotted(int v) { return std::to_string(v / 10) + "." + std::to_string(v % 10); }

// Why a renderer made by f cannot run on the registry's context ("" when it can, or no context is known yet).
std::string refusal(const std::string& name, const RendererFactory& f, const Registry& r) {
    if (r.gl_version == 0) return "";
    int need = f()->required_gl_version();
    if (need <= r.gl_version) return "";
    return "renderer '" + name + "' needs OpenGL " + dotted(need) + ", the context has " + dotted(r.gl_version) + " (" + r.context + ")";
}

template <class M>
std::string names_of(const M& m) {
    std::string s;
    for (auto& [k, v] : m) s += (s.empty() ? "" : ", ") + k;
    return s.empty() ? "none loaded" : s;
}

}  // namespace

std::vector<RenderObject> Renderer::collect(Frame& f, bool classic) {
    std::vector<RenderObject> out;
    Collector sink(f, *this, classic, out);
    Mat4f view = to_float(f.camera.view_matrix()), proj = to_float(f.camera.projection_matrix());
    TraversalState root_state;
    f.root.traverse(root_state, [&](const BaseNode& node, const TraversalState& st) {
        if (classic)
            node.draw(sink, st, f.modes);
        else
            node.emit(sink, st, f.modes);
    });
    double range = std::max(f.camera.far_plane() - f.camera.near_plane(), 1e-12);
    for (RenderObject& ro : out) {
        ro.view = view;
        ro.projection = proj;
        customize(ro);
        ro.program = frame_program(f, ro);
        Mat4f mv = mul(view, ro.model);
        ro.view_depth = float(std::clamp((-mv[14] - f.camera.near_plane()) / range, 0.0, 1.0));
        ro.sort_key = sort_key::make(ro, ro.view_depth);
    }
    return out;
}

void Renderer::sort(std::vector<RenderObject>& objects, SortMode mode) {
    if (mode != SortMode::Sorted) return;
    // Sort (key, index) pairs, then move each object once: render objects are large, their keys are not.
    std::vector<std::pair<uint64_t, uint32_t>> order(objects.size());
    for (size_t i = 0; i < objects.size(); ++i) order[i] = {objects[i].sort_key, uint32_t(i)};
    std::sort(order.begin(), order.end());  // ties keep emission order: the index is part of the pair
    std::vector<RenderObject> sorted;
    sorted.reserve(objects.size());
    for (auto& [key, i] : order) sorted.push_back(std::move(objects[i]));
    objects = std::move(sorted);
}

void Renderer::submit(Frame& f, const std::vector<RenderObject>& objects) {
    Backend& b = f.backend;
    uint32_t current = ~0u;
    for (const RenderObject& ro : objects) {
        if (!ro.program.valid()) continue;
        if (ro.program.id != current) {
            b.use_program(ro.program);
            current = ro.program.id;
            b.set_uniform("u_view", ro.view.data(), 16);
            b.set_uniform("u_projection", ro.projection.data(), 16);
            float viewport[2] = {float(f.width > 0 ? f.width : f.camera.width()), float(f.height > 0 ? f.height : f.camera.height())};
            b.set_uniform("u_viewport_px", viewport, 2);
            int n = int(std::min<size_t>(f.lights.size(), kMaxLights));
            std::vector<float> dirs, cols;
            for (int i = 0; i < n; ++i) {
                dirs.insert(dirs.end(), f.lights[i].direction.begin(), f.lights[i].direction.end());
                cols.insert(cols.end(), f.lights[i].color.begin(), f.lights[i].color.end());
            }
            b.set_uniform_int("u_num_lights", n);
            if (n) {
                b.set_uniform("u_light_dir[0]", dirs.data(), 4, n);
                b.set_uniform("u_light_color[0]", cols.data(), 4, n);
            }
        }
        b.set_uniform("u_model", ro.model.data(), 16);
        Mat4f modelview = mul(ro.view, ro.model);
        b.set_uniform("u_modelview", modelview.data(), 16);
        auto nm = normal_matrix(modelview);
        b.set_uniform("u_normal_matrix", nm.data(), 9);
        b.set_uniform("u_base_color", ro.material.base_color.data(), 4);
        b.set_uniform("u_specular", ro.material.specular.data(), 4);
        b.set_uniform("u_selection_color", ro.material.selection_color.data(), 4);
        b.set_uniform("u_ambient", &ro.material.ambient, 1);
        b.set_uniform("u_shininess", &ro.material.shininess, 1);
        b.set_uniform("u_point_size", &ro.state.point_size, 1);
        float transparency = 1.0f - ro.material.opacity;
        b.set_uniform("u_transparency", &transparency, 1);
        for (auto& [uniform, v] : ro.uniforms) b.set_uniform(uniform.c_str(), v.data(), 4);
        for (auto& [uniform, v] : ro.int_uniforms) b.set_uniform_int(uniform.c_str(), v);
        b.apply_state(ro.state);
        b.draw(ro);
    }
}

void Renderer::render(Frame& f) {
    BackendStats before = f.backend.stats();
    auto t0 = Clock::now();
    std::vector<RenderObject> objects = collect(f);
    f.stats.collect_ms = ms_since(t0);
    auto t1 = Clock::now();
    sort(objects, f.sort);
    f.stats.sort_ms = ms_since(t1);
    auto t2 = Clock::now();
    f.backend.save_state();
    draw_frame(f, objects);
    f.backend.restore_state();
    f.stats.submit_ms = ms_since(t2);
    f.stats.objects = objects.size();
    f.stats.draw_calls = f.backend.stats().draw_calls - before.draw_calls;
    f.stats.program_switches = f.backend.stats().program_binds - before.program_binds;
    f.stats.state_changes = f.backend.stats().state_changes - before.state_changes;
}

void register_renderer(const std::string& name, RendererFactory fn) {
    std::string why;
    {
        std::lock_guard<std::mutex> l(registry().mutex);
        Registry& r = registry();
        why = refusal(name, fn, r);
        r.renderers.erase(name);
        r.refused.erase(name);
        if (why.empty())
            r.renderers[name] = std::move(fn);
        else
            r.refused[name] = {std::move(fn), why};
    }
    note_registration("renderer", name);
    if (!why.empty()) log().error("render", why + ": not offered");
}

void set_context_gl(int gl_version, const std::string& description) {
    std::vector<std::string> refused;
    {
        std::lock_guard<std::mutex> l(registry().mutex);
        Registry& r = registry();
        r.gl_version = gl_version;
        r.context = description;
        // Every renderer is judged again: one refused by an earlier context may run on this one.
        for (auto& [name, entry] : r.refused) r.renderers[name] = std::move(entry.first);
        r.refused.clear();
        for (auto it = r.renderers.begin(); it != r.renderers.end();) {
            std::string why = refusal(it->first, it->second, r);
            if (why.empty()) {
                ++it;
                continue;
            }
            refused.push_back(why);
            r.refused[it->first] = {std::move(it->second), why};
            it = r.renderers.erase(it);
        }
    }
    for (auto& why : refused) log().error("render", why + ": not offered");
}

std::map<std::string, std::string> refused_renderers() {
    std::lock_guard<std::mutex> l(registry().mutex);
    std::map<std::string, std::string> m;
    for (auto& [name, entry] : registry().refused) m[name] = entry.second;
    return m;
}
void register_post_processor(const std::string& name, PostProcessorFactory fn) {
    std::lock_guard<std::mutex> l(registry().mutex);
    registry().post[name] = std::move(fn);
    note_registration("post-processor", name);
}
void unregister_renderer(const std::string& name) {
    if (name == kBasicRenderer) return;  // the core's own: always there
    std::lock_guard<std::mutex> l(registry().mutex);
    registry().renderers.erase(name);
    registry().refused.erase(name);
}
void unregister_post_processor(const std::string& name) {
    std::lock_guard<std::mutex> l(registry().mutex);
    registry().post.erase(name);
}
std::vector<std::string> renderer_names() {
    std::lock_guard<std::mutex> l(registry().mutex);
    std::vector<std::string> v;
    for (auto& [k, x] : registry().renderers) v.push_back(k);
    return v;
}
std::vector<std::string> post_processor_names() {
    std::lock_guard<std::mutex> l(registry().mutex);
    std::vector<std::string> v;
    for (auto& [k, x] : registry().post) v.push_back(k);
    return v;
}
std::unique_ptr<Renderer> create_renderer(const std::string& name) {
    std::lock_guard<std::mutex> l(registry().mutex);
    auto it = registry().renderers.find(name);
    if (it != registry().renderers.end()) return it->second();
    auto refused = registry().refused.find(name);
    if (refused != registry().refused.end()) throw InvalidInput(refused->second.second + " (valid: " + names_of(registry().renderers) + ")");
    throw InvalidInput("unknown renderer '" + name + "' (valid: " + names_of(registry().renderers) + ")");
}
std::unique_ptr<PostProcessor> create_post_processor(const std::string& name) {
    std::lock_guard<std::mutex> l(registry().mutex);
    auto it = registry().post.find(name);
    if (it == registry().post.end())
        throw InvalidInput("unknown post-processor '" + name + "' (valid: " + names_of(registry().post) + ")");
    return it->second();
}

void check_renderer_options(const Renderer& r, const std::map<std::string, double>& options) {
    std::vector<std::string> valid = r.option_names();
    for (auto& [key, value] : options) {
        if (std::find(valid.begin(), valid.end(), key) != valid.end()) continue;
        std::string list;
        for (auto& v : valid) list += (list.empty() ? "" : ", ") + v;
        throw InvalidInput("renderer '" + r.name() + "' has no option '" + key + "' (options: " + (list.empty() ? "none" : list) + ")");
    }
}

void check_gl_version(const Renderer& r, const Backend& b) {
    int need = r.required_gl_version(), have = b.gl_version();
    if (need <= have) return;
    std::string msg = "renderer '" + r.name() + "' needs OpenGL " + dotted(need) + ", the context has " + dotted(have) + " (" +
                      b.description() + ")";
    log().error("render", msg);
    throw InvalidInput(msg);
}

}  // namespace of
