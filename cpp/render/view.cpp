#include "openflipper/render/view.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "openflipper/core/errors.h"
#include "openflipper/core/logger.h"
#include "openflipper/render/basic_renderer.h"
#include "openflipper/render/context.h"
#include "openflipper/render/pass_targets.h"
#include "openflipper/scenegraph/object_node.h"

namespace of {

namespace {
const char* kCopyFragment = R"(#version 330 core
uniform sampler2D u_tex0;
out vec4 frag_color;
void main() { frag_color = texelFetch(u_tex0, ivec2(gl_FragCoord.xy), 0); }
)";

// The viewport's renderer, or the built-in one (warned once per name) when it is not offered:
// its plug-in did not load, or the context cannot run it. The options are the renderer's own.
std::unique_ptr<Renderer> viewport_renderer(const Viewport& v, std::map<std::string, double>& options) {
    try {
        auto r = create_renderer(v.renderer);
        check_renderer_options(*r, v.renderer_options);
        options = v.renderer_options;
        return r;
    } catch (const InvalidInput& e) {
        const std::vector<std::string> offered = renderer_names();
        bool missing = std::find(offered.begin(), offered.end(), v.renderer) == offered.end();
        if (!missing) throw;  // a bad option: the caller's to fix
        warn_once("renderer " + v.renderer, std::string(e.what()) + "; drawing with the built-in '" + kBasicRenderer + "' renderer");
        options.clear();
        return create_renderer(kBasicRenderer);
    }
}

void check_size(int w, int h) {
    if (w <= 0 || h <= 0) throw InvalidInput("view size must be positive, got " + std::to_string(w) + "x" + std::to_string(h));
}
}  // namespace

View::View(Scene& scene, int width, int height, Layout layout) : scene_(scene), width_(width), height_(height), layout_(layout) {
    check_size(width, height);
    set_layout(layout);
    view_all();
}

View::~View() {
    if (!render_context_exists()) return;
    if (target_.valid()) render_context().backend.destroy_target(target_);
    for (auto& [name, o] : overlays_) render_context().buffers.forget(static_cast<const void*>(o.get()));
    if (pointer_) render_context().buffers.forget(static_cast<const void*>(pointer_.get()));
}

void View::resize(int w, int h) {
    check_size(w, h);
    width_ = w;
    height_ = h;
    update_rects();
}

void View::set_layout(Layout layout) {
    layout_ = layout;
    size_t n = layout_viewports(layout, width_, height_).size();
    while (viewports_.size() < n) {
        Viewport v;
        if (!viewports_.empty()) {
            v = viewports_.back();
            v.camera = std::make_shared<Camera>(*viewports_.back().camera);
        }
        viewports_.push_back(v);
    }
    viewports_.resize(n);
    update_rects();
}

void View::update_rects() {
    auto rects = layout_viewports(layout_, width_, height_);
    for (size_t i = 0; i < viewports_.size(); ++i) {
        viewports_[i].rect = rects[i];
        viewports_[i].camera->set_viewport(std::max(rects[i].width, 1), std::max(rects[i].height, 1));
        viewports_[i].camera->set_scene_bounds(scene_.bounding_box());
    }
}

void View::set_samples(int s) {
    if (s < 0 || s > 16) throw InvalidInput("samples must lie in [0, 16]");
    samples_ = s;
}

Viewport& View::viewport(size_t i) {
    if (i >= viewports_.size()) throw IndexOutOfRange("viewport " + std::to_string(i) + " of " + std::to_string(viewports_.size()));
    return viewports_[i];
}

void View::view_all(bool tight) {
    BoundingBox b = scene_.bounding_box();
    for (auto& v : viewports_) {
        v.camera->set_scene_bounds(b);
        tight ? v.camera->view_all_tight(b) : v.camera->view_all(b);
    }
}

void View::set_renderer(size_t vp, const std::string& name) {
    create_renderer(name);  // validates (lists the valid names)
    Viewport& v = viewport(vp);
    if (v.renderer != name) v.renderer_options.clear();  // options belong to their renderer
    v.renderer = name;
}

void View::set_post_processors(size_t vp, const std::vector<std::string>& names) {
    for (auto& n : names) create_post_processor(n);
    viewport(vp).post_processors = names;
}

void View::render() { render_frame(nullptr); }
void View::render(Eye eye) { render_frame(&eye); }

void View::ensure_target(int width, int height) {
    Backend& b = render_context().backend;
    if (target_.valid() && target_w_ == width && target_h_ == height && target_samples_ == samples_) return;
    if (target_.valid()) b.destroy_target(target_);
    target_ = b.create_target(width, height, samples_);
    target_w_ = width;
    target_h_ = height;
    target_samples_ = samples_;
}

std::unique_ptr<BaseNode> View::build_root() {
    std::unique_ptr<BaseNode> root = build_scene_graph(scene_);
    for (auto& [name, o] : overlays_) root->add_child<FrustumNode>(o->camera, o->color, name).set_cache_key(o.get(), o->version);
    if (pointer_) root->add_child<LinesNode>(pointer_->lines, pointer_->color, "pointer").set_cache_key(pointer_.get(), pointer_->version);
    return root;
}

void View::render_frame(const Eye* only) {
    RenderContext& ctx = render_context();
    Backend& b = ctx.backend;
    int limit = b.max_viewport_dim();
    if (width_ > limit || height_ > limit)
        throw InvalidInput("view size " + std::to_string(width_) + "x" + std::to_string(height_) + " exceeds the context's limit of " +
                           std::to_string(limit) + " pixels per side (view.snapshot(width, height) renders larger images in tiles)");
    ensure_target(width_, height_);
    std::unique_ptr<BaseNode> root = build_root();
    stats_ = {};
    for (auto& v : viewports_) {
        if (v.rect.width <= 0 || v.rect.height <= 0) continue;
        v.camera->set_viewport(v.rect.width, v.rect.height);
        StereoMode mode = only ? StereoMode::Off : v.stereo;
        if (mode == StereoMode::Off) {
            draw_eye(v, v.camera->for_eye(only ? *only : v.camera->active_eye()), v.rect, *root);
            continue;
        }
        auto rects = stereo_eye_rects(mode, v.rect);
        if (mode == StereoMode::SideBySide || mode == StereoMode::TopBottom) {
            draw_eye(v, v.camera->for_eye(Eye::Left), rects[0], *root);
            draw_eye(v, v.camera->for_eye(Eye::Right), rects[1], *root);
            continue;
        }
        // Anaglyph: each eye's image is kept in a texture of its own, then both are composed into the viewport.
        TextureHandle eyes[2];
        const char* names[2] = {"stereo.left", "stereo.right"};
        for (int e = 0; e < 2; ++e) {
            draw_eye(v, v.camera->for_eye(e == 0 ? Eye::Left : Eye::Right), v.rect, *root);
            TargetHandle keep = pass_target(b, names[e], width_, height_, {TextureFormat::RGBA8});
            b.save_state();
            b.bind_target(keep, v.rect.x, v.rect.y, v.rect.width, v.rect.height);
            b.draw_fullscreen(fullscreen_program(b, ctx.shaders, "view.copy", kCopyFragment, 1), {b.target_color(target_)});
            eyes[e] = b.pass_texture(keep, 0);
            b.restore_state();
        }
        b.save_state();
        compose_anaglyph(b, ctx.shaders, target_, v.rect, eyes[0], eyes[1], anaglyph_matrices(mode));
        b.restore_state();
        b.resolve(target_, v.rect.x, v.rect.y, v.rect.width, v.rect.height);
    }
}

void View::render_tiled(int width, int height, int tile, Eye eye, uint8_t* color, float* depth) {
    check_size(width, height);
    if (tile < 0) throw InvalidInput("tile size must be >= 0 (0: the context's limit), got " + std::to_string(tile));
    Backend& b = render_context().backend;
    int limit = b.max_viewport_dim();
    tile = tile == 0 ? limit : std::min(tile, limit);
    std::unique_ptr<BaseNode> root = build_root();
    std::vector<ViewportRect> full = layout_viewports(layout_, width, height);
    int saved_w = width_, saved_h = height_;
    stats_ = {};
    std::vector<uint8_t> tile_color;
    std::vector<float> tile_depth;
    try {
        for (int ty = 0; ty < height; ty += tile)
            for (int tx = 0; tx < width; tx += tile) {
                int tw = std::min(tile, width - tx), th = std::min(tile, height - ty);
                width_ = tw, height_ = th;  // draw_eye's target size
                ensure_target(tw, th);
                for (size_t i = 0; i < viewports_.size(); ++i) {
                    const ViewportRect& r = full[i];
                    int x0 = std::max(r.x, tx), y0 = std::max(r.y, ty);
                    int x1 = std::min(r.x + r.width, tx + tw), y1 = std::min(r.y + r.height, ty + th);
                    if (x1 <= x0 || y1 <= y0) continue;
                    Camera cam = viewports_[i].camera->for_eye(eye);
                    cam.set_viewport(r.width, r.height);
                    cam.set_tile(r.width, r.height, x0 - r.x, y0 - r.y);
                    draw_eye(viewports_[i], cam, ViewportRect{x0 - tx, y0 - ty, x1 - x0, y1 - y0}, *root);
                }
                tile_color.resize(size_t(tw) * size_t(th) * 4);
                b.read_color(target_, tile_color.data());
                for (int y = 0; y < th; ++y)
                    std::copy_n(&tile_color[size_t(y) * size_t(tw) * 4], size_t(tw) * 4, color + (size_t(ty + y) * size_t(width) + size_t(tx)) * 4);
                if (!depth) continue;
                tile_depth.resize(size_t(tw) * size_t(th));
                b.read_depth(target_, tile_depth.data());
                for (int y = 0; y < th; ++y)
                    std::copy_n(&tile_depth[size_t(y) * size_t(tw)], size_t(tw), depth + size_t(ty + y) * size_t(width) + size_t(tx));
            }
    } catch (...) {
        width_ = saved_w, height_ = saved_h;
        throw;
    }
    width_ = saved_w, height_ = saved_h;
}

void View::draw_eye(Viewport& v, const Camera& camera, const ViewportRect& rect, const BaseNode& root) {
    RenderContext& ctx = render_context();
    Backend& b = ctx.backend;
    std::map<std::string, double> options;
    auto renderer = viewport_renderer(v, options);
    check_gl_version(*renderer, b);
    Camera cam = camera;
    cam.set_viewport(rect.width, rect.height);
    b.bind_target(target_, rect.x, rect.y, rect.width, rect.height);
    b.clear(v.background);
    Frame frame{b, ctx.shaders, ctx.buffers, root, cam, v.draw_mode, default_lights(), sort_mode};
    frame.target = target_;
    frame.x = rect.x, frame.y = rect.y, frame.width = rect.width, frame.height = rect.height;
    frame.target_width = width_, frame.target_height = height_;
    frame.options = options;
    renderer->render(frame);
    stats_.objects += frame.stats.objects;
    stats_.draw_calls += frame.stats.draw_calls;
    stats_.program_switches += frame.stats.program_switches;
    stats_.state_changes += frame.stats.state_changes;
    stats_.passes += frame.stats.passes;
    stats_.collect_ms += frame.stats.collect_ms;
    stats_.sort_ms += frame.stats.sort_ms;
    stats_.submit_ms += frame.stats.submit_ms;
    // Resolve each viewport on its own: a later viewport's resolve must not overwrite this one's post-processing.
    b.resolve(target_, rect.x, rect.y, rect.width, rect.height);
    for (auto& name : v.post_processors) {
        auto pp = create_post_processor(name);
        b.save_state();
        PostContext pc{b, ctx.shaders, {}, {}, target_, rect.x, rect.y, rect.width, rect.height, height_ - rect.y - rect.height, cam};
        b.begin_post(target_, rect.x, rect.y, rect.width, rect.height, pc.color, pc.depth);
        pp->process(pc);
        b.restore_state();
    }
}

void View::set_frustum(const std::string& name, const Camera& camera, Vec4f color) {
    auto& slot = overlays_[name];
    if (!slot) slot = std::make_unique<Overlay>();
    static std::atomic<uint64_t> versions{0};  // unique across views: a freed overlay's address may come back
    *slot = {camera, color, ++versions};
}

void View::set_pointer(const Vec3& p, const Vec3& normal, double size, Vec4f color) {
    double len = std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
    if (!(len > 0) || !std::isfinite(len)) throw InvalidInput("pointer normal must be a nonzero vector");
    if (!(size > 0) || !std::isfinite(size)) throw InvalidInput("pointer size must be > 0");
    Vec3 n{normal[0] / len, normal[1] / len, normal[2] / len};
    // Two tangents: n x (the axis least aligned with n), then n x that.
    int k = std::abs(n[0]) < std::abs(n[1]) ? (std::abs(n[0]) < std::abs(n[2]) ? 0 : 2) : (std::abs(n[1]) < std::abs(n[2]) ? 1 : 2);
    Vec3 axis{0, 0, 0};
    axis[size_t(k)] = 1;
    auto cross = [](const Vec3& a, const Vec3& b) { return Vec3{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; };
    Vec3 t = cross(n, axis);
    double tl = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
    for (double& x : t) x /= tl;
    Vec3 b = cross(n, t);
    std::vector<float> lines;
    auto point = [&](double u, double v, double w) {
        for (int i = 0; i < 3; ++i) lines.push_back(float(p[size_t(i)] + size * (u * t[size_t(i)] + v * b[size_t(i)] + w * n[size_t(i)])));
    };
    constexpr int kSegments = 24;
    constexpr double kTwoPi = 6.28318530717958647692;
    constexpr double kLift = 0.05;  // off the surface it lies on, so the depth test does not cut the ring
    for (int s = 0; s < kSegments; ++s) {
        double a0 = kTwoPi * s / kSegments, a1 = kTwoPi * (s + 1) / kSegments;
        point(std::cos(a0), std::sin(a0), kLift);
        point(std::cos(a1), std::sin(a1), kLift);
    }
    point(0, 0, 0);
    point(0, 0, 2);  // the normal
    static std::atomic<uint64_t> versions{0};
    pointer_ = std::make_unique<Pointer>(Pointer{std::move(lines), color, ++versions});
}

void View::clear_pointer() {
    if (pointer_ && render_context_exists()) render_context().buffers.forget(static_cast<const void*>(pointer_.get()));
    pointer_.reset();
}

void View::remove_overlay(const std::string& name) {
    auto it = overlays_.find(name);
    if (it == overlays_.end()) return;
    if (render_context_exists()) render_context().buffers.forget(static_cast<const void*>(it->second.get()));
    overlays_.erase(it);
}

std::vector<std::string> View::overlay_names() const {
    std::vector<std::string> names;
    for (auto& [name, o] : overlays_) names.push_back(name);
    return names;
}

std::vector<uint8_t> View::read_color() {
    std::vector<uint8_t> px(size_t(width()) * size_t(height()) * 4);
    read_color(px.data());
    return px;
}
std::vector<float> View::read_depth() {
    std::vector<float> px(size_t(width()) * size_t(height()));
    read_depth(px.data());
    return px;
}
void View::check_rendered() const {
    if (!target_.valid() || target_w_ != width_ || target_h_ != height_)
        throw InvalidInput("the view holds no image of its size " + std::to_string(width_) + "x" + std::to_string(height_) + ": render() first");
}
void View::read_color(uint8_t* out) {
    check_rendered();
    render_context().backend.read_color(target_, out);
}
void View::read_depth(float* out) {
    check_rendered();
    render_context().backend.read_depth(target_, out);
}

}  // namespace of
