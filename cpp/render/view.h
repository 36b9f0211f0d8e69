#pragma once
// View: a headless image of a Scene split into 1, 2 or 4 viewports, each
// with its own camera, renderer, draw modes and post-processors.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "openflipper/core/scene.h"
#include "openflipper/render/renderer.h"
#include "openflipper/render/stereo.h"
#include "openflipper/scenegraph/viewport.h"

namespace of {

struct Viewport {
    std::shared_ptr<Camera> camera = std::make_shared<Camera>();
    std::string renderer = "shaded";
    DrawMode draw_mode = DrawMode::Smooth;
    std::vector<std::string> post_processors;
    std::map<std::string, double> renderer_options;  // the renderer's (option_names); cleared when it changes
    Vec4f background{1, 1, 1, 1};
    StereoMode stereo = StereoMode::Off;  // both eyes of the camera (stereo.h)
    ViewportRect rect;
};

class View {
public:
    // Throws InvalidInput for a size <= 0 (the GL limit is checked on render).
    View(Scene& scene, int width, int height, Layout layout = Layout::Single);
    ~View();

    void resize(int width, int height);
    void set_layout(Layout layout);
    Layout layout() const { return layout_; }
    int width() const { return width_; }
    int height() const { return height_; }
    void set_samples(int samples);  // MSAA samples (0 = off)
    int samples() const { return samples_; }
    std::vector<Viewport>& viewports() { return viewports_; }
    Viewport& viewport(size_t i);  // throws IndexOutOfRange

    void view_all(bool tight = false);  // every viewport's camera frames the scene (Camera::view_all, or view_all_tight)
    void set_renderer(size_t vp, const std::string& name);  // throws InvalidInput listing valid names
    void set_post_processors(size_t vp, const std::vector<std::string>& names);
    SortMode sort_mode = SortMode::Sorted;

    // Renders all viewports; throws InvalidInput when the size exceeds the context limit.
    void render();
    // Renders every viewport as one eye sees it, in mono whatever its stereo mode.
    void render(Eye eye);
    // Renders the view as a width x height image, of any size, in tiles of at most `tile`
    // pixels a side (0: the context's limit): each tile's viewports draw their part of the
    // image through the sub-frustum of their camera (Camera::set_tile), every viewport in mono
    // as `eye` sees it. Writes color (width*height*4 bytes, rows top first) and, when not null,
    // depth (width*height floats). Post-processors run on each tile alone. The view's own size
    // stays. Throws InvalidInput for a size <= 0 or a tile < 0.
    void render_tiled(int width, int height, int tile, Eye eye, uint8_t* color, float* depth = nullptr);
    std::vector<uint8_t> read_color();  // (H, W, 4) rows top first
    std::vector<float> read_depth();    // (H, W) window depth, 1 = background
    void read_color(uint8_t* out);      // the same into caller memory (H*W*4 bytes): no extra copy
    void read_depth(float* out);        // H*W floats
    const FrameStats& last_stats() const { return stats_; }

    // Overlays drawn in every viewport with the scene: named frustums of other
    // cameras (a peer's view). Setting a name again moves its frustum.
    void set_frustum(const std::string& name, const Camera& camera, Vec4f color = {0, 1, 1, 1});
    void remove_overlay(const std::string& name);  // no-op for an unknown name
    // The 3D pointer: a ring of radius `size` just above the plane through `position`
    // normal to `normal`, with the normal drawn out of it, in every viewport
    // (and each eye: it shows at its depth in stereo). Throws InvalidInput for
    // a zero normal or a size <= 0.
    void set_pointer(const Vec3& position, const Vec3& normal, double size, Vec4f color = {1, 0.5f, 0, 1});
    void clear_pointer();
    bool has_pointer() const { return pointer_ != nullptr; }
    std::vector<std::string> overlay_names() const;
    TargetHandle target() const { return target_; }  // what the last render drew into (the app blits it)
    Scene& scene() { return scene_; }

private:
    void update_rects();
    void ensure_target(int width, int height);
    void check_rendered() const;  // throws InvalidInput unless the target holds an image of the view's size  // target_ of that size and samples_
    std::unique_ptr<BaseNode> build_root();     // the scene's graph with the view's overlays and pointer
    void render_frame(const Eye* only);
    // Clears rect, renders v's scene as `camera` sees it into it, resolves it and runs v's post-processors.
    void draw_eye(Viewport& v, const Camera& camera, const ViewportRect& rect, const BaseNode& root);
    Scene& scene_;
    int width_, height_;
    int samples_ = 0;
    Layout layout_;
    std::vector<Viewport> viewports_;
    TargetHandle target_;
    int target_w_ = 0, target_h_ = 0, target_samples_ = 0;
    FrameStats stats_;
    struct Overlay {
        Camera camera;
        Vec4f color;
        uint64_t version;
    };
    std::map<std::string, std::unique_ptr<Overlay>> overlays_;  // stable addresses: the GPU cache's keys
    struct Pointer {
        std::vector<float> lines;
        Vec4f color;
        uint64_t version;
    };
    std::unique_ptr<Pointer> pointer_;
};

}  // namespace of
