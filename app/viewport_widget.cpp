#include "viewport_widget.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QPainter>
#include <QSplitter>
#include <QSurfaceFormat>
#include <QThread>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "openflipper/core/logger.h"
#include "openflipper/render/context.h"
#include "openflipper/core/errors.h"
#include "python_env.h"
#include "selection_tool.h"
#include "viewport_pane.h"

namespace ofapp {

ViewportWidget::ViewportWidget(of::Scene& scene, of::Layout layout, QWidget* parent)
    : QWidget(parent), scene_(scene), view_(std::make_unique<of::View>(scene, 640, 480, layout)) {
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);  // sphere cursor
    setMinimumSize(160, 120);
    auto* lay = new QVBoxLayout(this);
    lay->setContentsMargins(0, 0, 0, 0);
    init_gl();
    rebuild_panes();
}

ViewportWidget::~ViewportWidget() {
    // Our GL objects die with the context; tell the render module before it goes.
    if (gl_ready_) {
        gl_->makeCurrent(surface_);
        view_.reset();
        of::release_external_context();
        gl_->doneCurrent();
    }
}

void ViewportWidget::init_gl() {
    if (of::render_context_exists()) {
        gl_error_ = "a render context existed before the window's (headless rendering ran first)";
        of::log().error("app", gl_error_);
        return;
    }
    gl_ = new QOpenGLContext(this);
    gl_->setFormat(QSurfaceFormat::defaultFormat());
    gl_->setShareContext(QOpenGLContext::globalShareContext());  // the panes' group (Qt::AA_ShareOpenGLContexts)
    surface_ = new QOffscreenSurface(nullptr, this);
    surface_->setFormat(gl_->format());
    surface_->create();
    if (!gl_->create() || !surface_->isValid()) {
        gl_error_ = "cannot create an OpenGL context for the viewports";
        of::log().error("app", gl_error_);
        return;
    }
    try {
        of::use_external_context([this] {
            // Qt's context lives on the GUI thread; a Python thread rendering here would break it.
            if (QThread::currentThread() != thread())
                throw std::runtime_error("in the desktop app, render from the GUI thread (the window owns the GL context)");
            gl_->makeCurrent(surface_);
        });
        const of::RenderContext& ctx = of::render_context();
        gl_ready_ = true;
        of::log().info("app", "viewport context: " + ctx.backend.description());
    } catch (const std::exception& e) {
        gl_error_ = e.what();
        of::log().error("app", std::string("cannot render in the window: ") + e.what());
    }
    Q_EMIT gl_initialized();
}

void ViewportWidget::rebuild_panes() {
    delete split_root_;  // the old panes and splitters with it
    panes_.clear();
    splitters_.clear();
    maximized_ = -1;
    for (size_t i = 0; i < count(); ++i) panes_.push_back(new ViewportPane(*this, int(i)));
    auto split = [this](Qt::Orientation o, QWidget* a, QWidget* b) {
        auto* s = new QSplitter(o);
        s->setObjectName(QString("split %1").arg(splitters_.size()));
        s->setChildrenCollapsible(false);
        s->addWidget(a);
        s->addWidget(b);
        s->setSizes({1 << 20, 1 << 20});  // equal parts of whatever space it gets
        connect(s, &QSplitter::splitterMoved, this, &ViewportWidget::pane_resized);
        return s;
    };
    switch (view_->layout()) {
        case of::Layout::Single: split_root_ = panes_[0]; break;
        case of::Layout::Horizontal: splitters_ = {split(Qt::Horizontal, panes_[0], panes_[1])}; break;
        case of::Layout::Vertical: splitters_ = {split(Qt::Vertical, panes_[0], panes_[1])}; break;
        case of::Layout::Quad: {
            QSplitter* top = split(Qt::Horizontal, panes_[0], panes_[1]);
            QSplitter* bottom = split(Qt::Horizontal, panes_[2], panes_[3]);
            splitters_ = {split(Qt::Vertical, top, bottom), top, bottom};  // the outer one first
            break;
        }
    }
    if (!splitters_.empty()) split_root_ = splitters_[0];
    layout()->addWidget(split_root_);
    sync_rects();
}

void ViewportWidget::resizeEvent(QResizeEvent* e) {
    QWidget::resizeEvent(e);
    double dpr = devicePixelRatioF();
    view_->resize(std::max(1, int(std::lround(width() * dpr))), std::max(1, int(std::lround(height() * dpr))));
    sync_rects();
}

void ViewportWidget::sync_rects() {
    double dpr = devicePixelRatioF();
    const int vw = view_->width(), vh = view_->height();
    for (size_t i = 0; i < panes_.size() && i < count(); ++i) {
        of::Viewport& v = view_->viewport(i);
        ViewportPane* p = panes_[i];
        if (p->isHidden()) {
            v.rect = {0, 0, 0, 0};  // not rendered while another viewport is maximized
            continue;
        }
        QPoint o = p->mapTo(this, QPoint(0, 0));
        int x = std::clamp(int(std::lround(o.x() * dpr)), 0, vw), y = std::clamp(int(std::lround(o.y() * dpr)), 0, vh);
        int w = std::clamp(int(std::lround(p->width() * dpr)), 0, vw - x), h = std::clamp(int(std::lround(p->height() * dpr)), 0, vh - y);
        v.rect = {x, y, w, h};
        v.camera->set_viewport(std::max(w, 1), std::max(h, 1));
    }
}

void ViewportWidget::pane_resized() {
    sync_rects();
    update();
}

void ViewportWidget::update() {
    QWidget::update();
    for (ViewportPane* p : panes_) p->update();
}

void ViewportWidget::refresh_bounds() {
    of::BoundingBox b = scene_.bounding_box();
    for (auto& vp : view_->viewports()) vp.camera->set_scene_bounds(b);
}

void ViewportWidget::render_frame() {
    gl_->makeCurrent(surface_);
    refresh_bounds();
    sync_rects();
    view_->render();
    gl_->functions()->glFinish();  // the panes read the result from their own contexts
    have_frame_ = true;
    ++frames_rendered_;
    painted_signature_ = state_signature();
}

namespace {
std::runtime_error no_context(const std::string& why) {
    return std::runtime_error("the window has no GL context" + (why.empty() ? "" : ": " + why));
}
}  // namespace

void ViewportWidget::render_now() {
    if (!gl_ready_) throw no_context(gl_error_);
    render_frame();
    update();  // show it
}

void ViewportWidget::render_view(of::Eye eye) {
    gl_->makeCurrent(surface_);
    refresh_bounds();
    sync_rects();
    view_->render(eye);
    gl_->functions()->glFinish();
    have_frame_ = true;
}

void ViewportWidget::render_eye(of::Eye eye) {
    if (!gl_ready_) throw no_context(gl_error_);
    render_view(eye);
    painted_signature_.clear();  // the panes show the usual frame again at their next paint
    update();
}

void ViewportWidget::render_tiled(int width, int height, int tile, of::Eye eye, uint8_t* color, float* depth) {
    if (!gl_ready_) throw no_context(gl_error_);
    gl_->makeCurrent(surface_);
    refresh_bounds();
    try {
        view_->render_tiled(width, height, tile, eye, color, depth);
    } catch (...) {
        render_frame();
        throw;
    }
    render_frame();  // the tiles took the view's target: the window's frame again
    update();
}

int ViewportWidget::max_image_size() {
    if (!gl_ready_) throw no_context(gl_error_);
    gl_->makeCurrent(surface_);
    return of::render_context().backend.max_viewport_dim();
}

std::string ViewportWidget::quad_buffer_unavailable() const {
    const char* what = "quad_buffer stereo needs a GL context with stereo buffers: ";
    if (!gl_ready_) return what + std::string("the window has no GL context") + (gl_error_.empty() ? "" : " (" + gl_error_ + ")");
    if (!QSurfaceFormat::defaultFormat().stereo())
        return what + std::string("none were asked for (set OPENFLIPPER_STEREO_BUFFERS=1 or the view/stereo_buffers setting, then restart)");
    // Qt gives the nearest format when a stereo one is refused; the context then reports stereo() false.
    QOpenGLContext* shown = panes_.empty() ? nullptr : panes_[0]->context();
    if (!(shown ? shown->format() : gl_->format()).stereo())
        return what + std::string("the driver did not grant the stereo buffers asked for");
#if QT_VERSION < QT_VERSION_CHECK(6, 5, 0)
    return what + std::string("Qt ") + qVersion() + "'s QOpenGLWidget shows one buffer (stereo widgets need Qt 6.5)";
#else
    return "";
#endif
}

void ViewportWidget::set_quad_buffer(size_t i, bool on) {
    of::Viewport& v = viewport(i);  // throws IndexOutOfRange
    if (on) {
        std::string why = quad_buffer_unavailable();
        if (!why.empty()) {
            of::log().warning("app", "viewport " + std::to_string(i) + ": " + why);
            throw std::runtime_error(why);
        }
        v.stereo = of::StereoMode::Off;  // each eye goes to its own buffer in mono
    }
    quad_buffer_.resize(std::max(quad_buffer_.size(), count()), false);
    quad_buffer_[i] = on;
    update();
}

unsigned ViewportWidget::eye_texture(of::Eye eye) {
    if (!gl_ready_ || (paused_ && paused_())) return frame_texture();
    try {
        render_view(eye);
    } catch (const std::exception& e) {
        of::log().error("render", e.what());
        return 0;
    }
    frame_fresh_ = false;  // the other panes want the usual frame (no update(): this runs inside a paint)
    auto& backend = of::render_context().backend;
    return backend.gl_name(backend.target_color(view_->target()));
}

unsigned ViewportWidget::frame_texture() {
    if (!gl_ready_) return 0;
    bool paused = paused_ && paused_();
    if (!frame_fresh_ && !paused) {
        try {
            render_frame();
            render_error_.clear();
        } catch (const std::exception& e) {
            if (render_error_ != e.what()) of::log().error("render", e.what());
            render_error_ = e.what();
        }
        frame_fresh_ = true;  // the other panes painted in this turn show the same frame
        QTimer::singleShot(0, this, [this] { frame_fresh_ = false; });
    }
    if (!have_frame_) return 0;
    auto& backend = of::render_context().backend;
    return backend.gl_name(backend.target_color(view_->target()));
}

void ViewportWidget::paint_overlay(QPainter& p, int i, QRectF r) {
    if (size_t(i) >= count()) return;
    if (tool_) {
        const of::Camera& cam = *view_->viewport(size_t(i)).camera;
        double dist = std::sqrt(std::pow(cam.eye()[0] - cam.center()[0], 2) + std::pow(cam.eye()[1] - cam.center()[1], 2) +
                                std::pow(cam.eye()[2] - cam.center()[2], 2));
        double half = cam.projection() == of::Camera::Projection::Orthographic ? cam.ortho_half_height()
                                                                               : dist * std::tan(cam.fovy_deg() * M_PI / 360.0);
        tool_->paint(p, i, half > 0 ? r.height() / (2 * half) : 0);
    }
    if (count() > 1) {
        bool act = i == active_;
        p.setPen(QPen(act ? QColor(40, 110, 220) : QColor(150, 150, 150), act ? 2 : 1));
        p.setBrush(Qt::NoBrush);
        p.drawRect(r.adjusted(act ? 1 : 0.5, act ? 1 : 0.5, act ? -1 : -0.5, act ? -1 : -0.5));
        const of::Viewport& v = view_->viewport(size_t(i));
        p.setPen(QColor(90, 90, 90));
        p.drawText(r.adjusted(6, 4, -6, -4), Qt::AlignBottom | Qt::AlignLeft,
                   QString("%1: %2, %3").arg(i).arg(QString::fromStdString(v.renderer), QString::fromStdString(of::draw_mode_to_string(v.draw_mode))));
    }
    std::string msg = !gl_error_.empty() ? gl_error_ : render_error_;
    if (!msg.empty() || (paused_ && paused_())) {
        p.setPen(msg.empty() ? QColor(40, 40, 40) : QColor(200, 0, 0));
        p.drawText(r.adjusted(8, 8, -8, -8), Qt::AlignTop | Qt::AlignLeft | Qt::TextWordWrap,
                   msg.empty() ? QString("a job is running...") : QString::fromStdString(msg));
    }
}

void ViewportWidget::set_maximized(int i) {
    if (i < -1 || i >= int(count())) throw of::IndexOutOfRange("viewport " + std::to_string(i) + " of " + std::to_string(count()));
    maximized_ = panes_.size() > 1 ? i : -1;
    for (size_t k = 0; k < panes_.size(); ++k) panes_[k]->setVisible(maximized_ < 0 || int(k) == maximized_);
    if (splitters_.size() == 3)  // quad: a row whose panes are both hidden goes too
        for (int row : {0, 1}) splitters_[size_t(row + 1)]->setVisible(maximized_ < 0 || maximized_ / 2 == row);
    sync_rects();
    update();
}

std::vector<std::vector<int>> ViewportWidget::split_sizes() const {
    std::vector<std::vector<int>> out;
    for (QSplitter* s : splitters_) {
        std::vector<int> sizes;
        for (int v : s->sizes()) sizes.push_back(v);
        out.push_back(sizes);
    }
    return out;
}

void ViewportWidget::set_split_sizes(const std::vector<std::vector<int>>& sizes) {
    if (sizes.size() != splitters_.size())
        throw of::InvalidInput("the " + std::string(of::layout_name(view_->layout())) + " layout has " + std::to_string(splitters_.size()) +
                               " divider(s), got sizes for " + std::to_string(sizes.size()));
    for (size_t k = 0; k < sizes.size(); ++k) {
        if (sizes[k].size() != 2 || sizes[k][0] <= 0 || sizes[k][1] <= 0)
            throw of::InvalidInput("split sizes must be two positive sizes per divider");
        splitters_[k]->setSizes({sizes[k][0], sizes[k][1]});
    }
    pane_resized();
}

QSplitter* ViewportWidget::splitter(size_t k) const { return k < splitters_.size() ? splitters_[k] : nullptr; }

std::string ViewportWidget::state_signature() const {
    std::ostringstream s;
    s.precision(17);
    for (auto& vp : view_->viewports()) {
        for (double v : vp.camera->view_matrix()) s << v << ',';
        for (double v : vp.camera->projection_matrix()) s << v << ',';
        s << vp.renderer << '|' << uint32_t(vp.draw_mode) << '|';
        for (auto& pp : vp.post_processors) s << pp << ';';
        for (float c : vp.background) s << c << ',';
        s << int(vp.stereo) << '|';
        s << quad_buffer(size_t(&vp - view_->viewports().data())) << '|';
        for (auto& [k, v] : vp.renderer_options) s << k << '=' << v << ';';
    }
    s << view_->samples();
    return s.str();
}

void ViewportWidget::repaint_if_view_changed() {
    if (gl_ready_ && state_signature() != painted_signature_) update();
}

void ViewportWidget::set_pointer_follows(bool on) {
    pointer_follows_ = on;
    if (!on && gl_ready_) {
        view_->clear_pointer();
        update();
    }
}

void ViewportWidget::move_pointer() {
    pointer_pending_ = false;
    if (!pointer_follows_ || !gl_ready_ || (paused_ && paused_())) return;
    QPointF px = pointer_pos_ * devicePixelRatioF();
    // One implementation of the pointer's placement (depth and normal under the pixel): openflipper.View.pointer_at.
    bool ok = with_python("3D pointer", [&] { py::module_::import("openflipper.app").attr("view").attr("pointer_at")(px.x(), px.y()); });
    if (!ok) {  // logged once: a failing placement would fail again at every move
        of::log().warning("app", "the 3D pointer no longer follows the mouse (View > 3D pointer follows the mouse turns it on again)");
        pointer_follows_ = false;
    }
    update();
}

void ViewportWidget::set_active(int i) {
    if (i < 0 || size_t(i) >= count() || i == active_) return;
    active_ = i;
    update();
    Q_EMIT active_changed(i);
}

void ViewportWidget::set_layout(of::Layout layout) {
    view_->set_layout(layout);
    quad_buffer_.clear();  // the viewports are new
    rebuild_panes();
    if (size_t(active_) >= count()) active_ = 0;
    refresh_bounds();
    update();
    Q_EMIT layout_changed();
    Q_EMIT active_changed(active_);
}

QRectF ViewportWidget::viewport_rect(size_t i) const {
    if (i >= panes_.size()) throw of::IndexOutOfRange("viewport " + std::to_string(i) + " of " + std::to_string(panes_.size()));
    const ViewportPane* p = panes_[i];
    if (p->isHidden()) return QRectF();
    return QRectF(QPointF(p->mapTo(this, QPoint(0, 0))), QSizeF(p->size()));
}

int ViewportWidget::viewport_at(QPointF pos) const {
    for (size_t i = 0; i < panes_.size(); ++i)
        if (viewport_rect(i).contains(pos)) return int(i);
    return -1;
}

QPointF ViewportWidget::to_viewport(size_t i, QPointF pos) const {
    return (pos - viewport_rect(i).topLeft()) * devicePixelRatioF();
}

void ViewportWidget::view_all(int i) {
    refresh_bounds();
    of::BoundingBox b = scene_.bounding_box();
    for (size_t k = 0; k < count(); ++k)
        if (i < 0 || size_t(i) == k) view_->viewport(k).camera->view_all(b);
    update();
}

std::vector<uint8_t> ViewportWidget::read_color(size_t i, int& w, int& h) {
    if (gl_ready_) gl_->makeCurrent(surface_);
    const of::ViewportRect r = view_->viewport(i).rect;
    std::vector<uint8_t> all = view_->read_color(), out(size_t(r.width) * r.height * 4);
    for (int y = 0; y < r.height; ++y)
        std::copy_n(&all[(size_t(r.y + y) * view_->width() + r.x) * 4], size_t(r.width) * 4, &out[size_t(y) * r.width * 4]);
    w = r.width;
    h = r.height;
    return out;
}

// -- input --------------------------------------------------------------------

bool ViewportWidget::intercepted(const of::InputEvent& e) const { return of::input_interceptors().offer(e); }

void ViewportWidget::mousePressEvent(QMouseEvent* e) {
    int vp = viewport_at(e->position());
    if (vp < 0) return;
    if (intercepted(input_event(of::InputEvent::Type::MousePress, *e, vp, to_viewport(size_t(vp), e->position())))) return;
    set_active(vp);
    last_pos_ = e->position();
    if (tool_ && tool_->active() && e->button() == Qt::LeftButton && !(e->modifiers() & Qt::AltModifier)) {
        tool_drag_ = true;
        drag_viewport_ = vp;
        tool_->press(vp, to_viewport(size_t(vp), e->position()), e->modifiers() & Qt::ControlModifier);
        return;
    }
    drag_ = drag_kind(e->button(), e->modifiers());
    drag_viewport_ = vp;
}

void ViewportWidget::mouseDoubleClickEvent(QMouseEvent* e) {
    int vp = viewport_at(e->position());
    if (vp < 0 || (tool_ && tool_->active()) || count() < 2) return mousePressEvent(e);
    set_maximized(maximized_ == vp ? -1 : vp);  // a double click maximizes a viewport, another one brings the others back
}

void ViewportWidget::mouseMoveEvent(QMouseEvent* e) {
    int at = drag_viewport_ >= 0 ? drag_viewport_ : viewport_at(e->position());
    if (at >= 0 && size_t(at) < count() &&
        intercepted(input_event(of::InputEvent::Type::MouseMove, *e, at, to_viewport(size_t(at), e->position()))))
        return;
    if (tool_drag_) {
        tool_->move(drag_viewport_, to_viewport(size_t(drag_viewport_), e->position()));
        update();
        return;
    }
    if (drag_ != DragKind::None && drag_viewport_ >= 0 && size_t(drag_viewport_) < count()) {
        refresh_bounds();
        apply_drag(*view_->viewport(size_t(drag_viewport_)).camera, drag_, (e->position() - last_pos_) * devicePixelRatioF());
        last_pos_ = e->position();
        update();
        return;
    }
    int vp = viewport_at(e->position());
    if (tool_ && vp >= 0) {
        tool_->hover(vp, to_viewport(size_t(vp), e->position()));
        update();
    }
    if (pointer_follows_ && vp >= 0) {
        pointer_pos_ = e->position();
        if (!pointer_pending_) {  // moves that arrive in one turn of the event loop place it once
            pointer_pending_ = true;
            QTimer::singleShot(0, this, &ViewportWidget::move_pointer);
        }
    }
}

void ViewportWidget::mouseReleaseEvent(QMouseEvent* e) {
    int at = drag_viewport_ >= 0 ? drag_viewport_ : viewport_at(e->position());
    if (at >= 0 && size_t(at) < count() &&
        intercepted(input_event(of::InputEvent::Type::MouseRelease, *e, at, to_viewport(size_t(at), e->position())))) {
        drag_ = DragKind::None;
        return;
    }
    if (tool_drag_) {
        tool_drag_ = false;
        tool_->release(drag_viewport_, to_viewport(size_t(drag_viewport_), e->position()));
        update();
        return;
    }
    drag_ = DragKind::None;
    drag_viewport_ = -1;
}

void ViewportWidget::wheelEvent(QWheelEvent* e) {
    int vp = viewport_at(e->position());
    if (vp < 0) return;
    if (intercepted(input_event(*e, vp, to_viewport(size_t(vp), e->position())))) return;
    double steps = e->angleDelta().y() / 120.0;
    if (tool_ && tool_->active() && tool_->metaphor() == "sphere") {
        tool_->wheel(steps);  // the wheel sizes the selection sphere
    } else {
        refresh_bounds();
        apply_wheel(*view_->viewport(size_t(vp)).camera, steps);
    }
    update();
}

void ViewportWidget::keyPressEvent(QKeyEvent* e) {
    if (intercepted(input_event(of::InputEvent::Type::KeyPress, *e, active_))) return;
    if (e->key() == Qt::Key_A && !(e->modifiers() & (Qt::ControlModifier | Qt::AltModifier))) {
        view_all(active_);
        return;
    }
    refresh_bounds();
    if (apply_key(*view_->viewport(size_t(active_)).camera, e->key(), e->modifiers())) {
        update();
        return;
    }
    QWidget::keyPressEvent(e);
}

}  // namespace ofapp
