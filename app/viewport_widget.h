#pragma once
// ViewportWidget: the window's 3D area. One QOpenGLWidget whose Qt context
// is the process's render context (of::use_external_context), showing an
// of::View split into 1, 2 or 4 viewports, each with its own camera,
// renderer, draw modes and post-processors. paintGL renders the view with
// the same renderer code as headless snapshots and blits its target into
// the widget; lasso and sphere overlays are painted on top.
#include <QOpenGLExtraFunctions>
#include <QOpenGLWidget>
#include <QTimer>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "navigation.h"
#include "openflipper/render/view.h"

namespace ofapp {

class SelectionTool;

class ViewportWidget : public QOpenGLWidget, protected QOpenGLExtraFunctions {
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
    // Renders now (makes the context current): for snapshots from Python.
    void render_now();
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
    void initializeGL() override;
    void resizeGL(int w, int h) override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;
    void wheelEvent(QWheelEvent* e) override;
    void keyPressEvent(QKeyEvent* e) override;

private:
    void refresh_bounds();
    bool intercepted(const of::InputEvent& e) const;  // an interceptor consumed it (openflipper/core/input_event.h)
    void paint_overlay();
    std::string state_signature() const;  // cameras, renderers, modes: repaint when it changes
    void watch();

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
    QTimer watch_timer_;
};

}  // namespace ofapp
