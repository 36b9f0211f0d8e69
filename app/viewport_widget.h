#pragma once
// ViewportWidget: the window's 3D area, an of::View split into 1, 2 or 4
// viewports, each with its own camera, renderer, draw modes and
// post-processors, and each shown by its own widget (viewport_pane.h) in
// QSplitters whose dividers drag; any viewport can be maximized. Its Qt
// context (offscreen, in the panes' context group) is the process's render
// context (of::use_external_context): the view renders there with the same
// renderer code as headless snapshots, every viewport at its pane's place
// and size, and each pane shows its part. Input from every pane arrives
// here, in this widget's coordinates; lasso and sphere overlays are painted
// by the panes on top.
#include <QTimer>
#include <QWidget>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "navigation.h"
#include "openflipper/render/view.h"

class QOffscreenSurface;
class QOpenGLContext;
class QPainter;
class QSplitter;

namespace ofapp {

class SelectionTool;
class ViewportPane;

class ViewportWidget : public QWidget {
    Q_OBJECT
public:
    ViewportWidget(of::Scene& scene, of::Layout layout, QWidget* parent = nullptr);
    ~ViewportWidget() override;

    of::View& view() { return *view_; }
    size_t count() const { return view_->viewports().size(); }
    of::Viewport& viewport(size_t i) { return view_->viewport(i); }  // throws IndexOutOfRange
    int active() const { return active_; }                           // the viewport menus act on
    void set_active(int i);
    void set_layout(of::Layout layout);
    int viewport_at(QPointF widget_pos) const;   // -1 outside every viewport
    QRectF viewport_rect(size_t i) const;        // in widget (logical) pixels
    QPointF to_viewport(size_t i, QPointF widget_pos) const;  // -> that viewport's pixels (top-left origin)

    void view_all(int i = -1);                   // one viewport, or all (-1)
    // One viewport over the whole area (-1: all again); throws IndexOutOfRange.
    void set_maximized(int i);
    int maximized() const { return maximized_; }
    // The dividers: each splitter's pane sizes (logical pixels), outer splitter first; [] for a single viewport.
    std::vector<std::vector<int>> split_sizes() const;
    void set_split_sizes(const std::vector<std::vector<int>>& sizes);  // throws InvalidInput for a wrong shape
    QSplitter* splitter(size_t k) const;  // nullptr past the last
    void update();  // repaints every pane (hides QWidget::update: callers mean the viewports)

    // For the panes: the color texture of the current frame (rendered now if this turn of the event loop
    // has none yet), 0 when there is none; its place in each pane's viewport; what each paints on top.
    unsigned frame_texture();
    // The same for one eye (quad-buffered panes): every viewport rendered in mono as `eye` sees it; the
    // next frame_texture() renders the usual frame again.
    unsigned eye_texture(of::Eye eye);
    void pane_resized();
    void paint_overlay(QPainter& p, int i, QRectF pane);
    // Renders now (makes the context current): for snapshots from Python.
    void render_now();
    // Renders every viewport in mono as `eye` sees it (the window's frame then holds that render).
    void render_eye(of::Eye eye);
    // A width x height image of the view (the layout's equal split, the viewports' cameras) in tiles of
    // at most `tile` pixels a side (0: the context's limit), as of::View::render_tiled; the window's
    // frame is rendered again after it. Throws when the window has no GL context.
    void render_tiled(int width, int height, int tile, of::Eye eye, uint8_t* color, float* depth);
    int max_image_size();
    // Frames rendered since the window opened (each paint of the panes that needed a new frame).
    uint64_t frames_rendered() const { return frames_rendered_; }
    // Repaints if a camera, renderer, draw mode, post-processor, background or stereo mode changed
    // since the last frame. Cameras publish no event, so the window calls this when Python has run
    // on the GUI thread (the console, a script, a callback, queued event subscribers): the one place
    // they change outside this widget's own input.
    void repaint_if_view_changed();
    // Quad-buffered stereo ("quad_buffer"): the viewport's left eye in GL_BACK_LEFT, its right in
    // GL_BACK_RIGHT. Only a window whose GL context has stereo buffers can show it (asked for with
    // OPENFLIPPER_STEREO_BUFFERS=1 or the view/stereo_buffers setting, see application.cpp).
    // quad_buffer_unavailable() says why it cannot ("" when it can); set_quad_buffer(i, true) then
    // logs that reason and throws, leaving the viewport's mode as it was.
    std::string quad_buffer_unavailable() const;
    bool quad_buffer(size_t i) const { return i < quad_buffer_.size() && quad_buffer_[i]; }
    void set_quad_buffer(size_t i, bool on);
    // The 3D pointer follows the mouse over the viewports (of.app.window.pointer).
    void set_pointer_follows(bool on);
    bool pointer_follows() const { return pointer_follows_; }
    // The last rendered pixels of viewport i: (h, w, 4) rows top first.
    std::vector<uint8_t> read_color(size_t i, int& w, int& h);

    void set_selection_tool(SelectionTool* tool) { tool_ = tool; }
    // While it returns true (a job runs and may be writing objects) the widget
    // shows its last frame instead of reading the scene.
    void set_pause_check(std::function<bool()> fn) { paused_ = std::move(fn); }
    bool gl_ready() const { return gl_ready_; }
    const std::string& gl_error() const { return gl_error_; }

Q_SIGNALS:
    void active_changed(int index);
    void layout_changed();
    void gl_initialized();

protected:
    void resizeEvent(QResizeEvent* e) override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseDoubleClickEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;
    void wheelEvent(QWheelEvent* e) override;
    void keyPressEvent(QKeyEvent* e) override;

private:
    void init_gl();
    void rebuild_panes();  // for the layout
    void sync_rects();     // the view's viewport rects from the panes' places
    void render_frame();
    void render_view(of::Eye eye);  // renders the view as the eye sees it, current on the render surface
    void refresh_bounds();
    bool intercepted(const of::InputEvent& e) const;  // an interceptor consumed it (openflipper/core/input_event.h)
    std::string state_signature() const;  // cameras, renderers, modes: repaint when it changes
    void move_pointer();  // to the last hover position (one update per turn of the event loop)

    of::Scene& scene_;
    std::unique_ptr<of::View> view_;
    int active_ = 0;
    SelectionTool* tool_ = nullptr;
    std::function<bool()> paused_;
    // Navigation drag in progress.
    DragKind drag_ = DragKind::None;
    int drag_viewport_ = -1;
    QPointF last_pos_;
    bool tool_drag_ = false;
    bool gl_ready_ = false, have_frame_ = false;
    std::string gl_error_, render_error_;
    std::string painted_signature_;
    uint64_t frames_rendered_ = 0;
    bool pointer_follows_ = false, pointer_pending_ = false;
    QPointF pointer_pos_;  // widget coordinates
    QOpenGLContext* gl_ = nullptr;  // the render context
    QOffscreenSurface* surface_ = nullptr;
    QWidget* split_root_ = nullptr;
    std::vector<ViewportPane*> panes_;     // by viewport index
    std::vector<QSplitter*> splitters_;    // outer first
    int maximized_ = -1;
    bool frame_fresh_ = false;  // rendered in this turn of the event loop
    std::vector<bool> quad_buffer_;  // by viewport index: shown quad-buffered (the view's own mode is then off)
};

}  // namespace ofapp
