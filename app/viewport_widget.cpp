#include "viewport_widget.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QPainter>
#include <QThread>
#include <QWheelEvent>
#include <cmath>
#include <sstream>

#include "openflipper/core/logger.h"
#include "openflipper/render/context.h"
#include "selection_tool.h"

namespace ofapp {

ViewportWidget::ViewportWidget(of::Scene& scene, of::Layout layout, QWidget* parent)
    : QOpenGLWidget(parent), scene_(scene), view_(std::make_unique<of::View>(scene, 640, 480, layout)) {
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);  // sphere cursor
    setMinimumSize(160, 120);
    // Python may move cameras or switch renderers at any time: repaint when the state changes.
    connect(&watch_timer_, &QTimer::timeout, this, &ViewportWidget::watch);
    watch_timer_.start(40);
}

ViewportWidget::~ViewportWidget() {
    // ~QOpenGLWidget destroys the context after this object is gone: no callback into it then.
    if (context()) disconnect(context(), nullptr, this, nullptr);
    // Our GL objects die with Qt's context; tell the render module before it goes.
    if (gl_ready_) {
        makeCurrent();
        view_.reset();
        of::release_external_context();
        doneCurrent();
    }
}

void ViewportWidget::initializeGL() {
    initializeOpenGLFunctions();
    if (of::render_context_exists()) {
        gl_error_ = "a render context existed before the window's (headless rendering ran first)";
        of::log().error("app", gl_error_);
        return;
    }
    try {
        of::use_external_context([this] {
            // Qt's context lives on the GUI thread; a Python thread rendering here would break it.
            if (QThread::currentThread() != thread())
                throw std::runtime_error("in the desktop app, render from the GUI thread (the window owns the GL context)");
            makeCurrent();
        });
        const of::RenderContext& ctx = of::render_context();
        gl_ready_ = true;
        of::log().info("app", "viewport context: " + ctx.backend.description());
    } catch (const std::exception& e) {
        gl_error_ = e.what();
        of::log().error("app", std::string("cannot render in the window: ") + e.what());
    }
    connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] {
        gl_ready_ = false;
        of::release_external_context();
    });
    Q_EMIT gl_initialized();
}

void ViewportWidget::resizeGL(int w, int h) {
    double dpr = devicePixelRatioF();
    view_->resize(std::max(1, int(std::lround(w * dpr))), std::max(1, int(std::lround(h * dpr))));
}

void ViewportWidget::refresh_bounds() {
    of::BoundingBox b = scene_.bounding_box();
    for (auto& vp : view_->viewports()) vp.camera->set_scene_bounds(b);
}

void ViewportWidget::render_now() {
    if (!gl_ready_) throw std::runtime_error("the window has no GL context" + (gl_error_.empty() ? "" : ": " + gl_error_));
    makeCurrent();
    refresh_bounds();
    view_->render();
    have_frame_ = true;
}

void ViewportWidget::paintGL() {
    bool paused = paused_ && paused_();
    if (gl_ready_ && !paused) {
        try {
            refresh_bounds();
            view_->render();
            have_frame_ = true;
            render_error_.clear();
            painted_signature_ = state_signature();
        } catch (const std::exception& e) {
            if (render_error_ != e.what()) of::log().error("render", e.what());
            render_error_ = e.what();
        }
    }
    GLuint target = defaultFramebufferObject();
    if (have_frame_) {
        GLuint fbo = of::render_context().backend.gl_framebuffer(view_->target());
        int w = view_->width(), h = view_->height();
        glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
        glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    } else {
        glBindFramebuffer(GL_FRAMEBUFFER, target);
        glClearColor(0.3f, 0.3f, 0.3f, 1.f);
        glClear(GL_COLOR_BUFFER_BIT);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, target);
    paint_overlay();
}

void ViewportWidget::paint_overlay() {
    QPainter p(this);
    size_t n = count();
    for (size_t i = 0; i < n; ++i) {
        QRectF r = viewport_rect(i);
        p.save();
        p.setClipRect(r);
        p.translate(r.topLeft());
        if (tool_) {
            const of::Camera& cam = *view_->viewport(i).camera;
            double dist = std::sqrt(std::pow(cam.eye()[0] - cam.center()[0], 2) + std::pow(cam.eye()[1] - cam.center()[1], 2) +
                                    std::pow(cam.eye()[2] - cam.center()[2], 2));
            double half = cam.projection() == of::Camera::Projection::Orthographic ? cam.ortho_half_height()
                                                                                   : dist * std::tan(cam.fovy_deg() * M_PI / 360.0);
            tool_->paint(p, int(i), half > 0 ? r.height() / (2 * half) : 0);
        }
        p.restore();
        if (n > 1) {
            bool act = int(i) == active_;
            p.setPen(QPen(act ? QColor(40, 110, 220) : QColor(150, 150, 150), act ? 2 : 1));
            p.setBrush(Qt::NoBrush);
            p.drawRect(r.adjusted(act ? 1 : 0.5, act ? 1 : 0.5, act ? -1 : -0.5, act ? -1 : -0.5));
            const of::Viewport& v = view_->viewport(i);
            p.setPen(QColor(90, 90, 90));
            p.drawText(r.adjusted(6, 4, -6, -4), Qt::AlignBottom | Qt::AlignLeft,
                       QString("%1: %2, %3").arg(i).arg(QString::fromStdString(v.renderer), QString::fromStdString(of::draw_mode_to_string(v.draw_mode))));
        }
    }
    std::string msg = !gl_error_.empty() ? gl_error_ : render_error_;
    if (!msg.empty() || (paused_ && paused_())) {
        p.setPen(msg.empty() ? QColor(40, 40, 40) : QColor(200, 0, 0));
        p.drawText(rect().adjusted(8, 8, -8, -8), Qt::AlignTop | Qt::AlignLeft | Qt::TextWordWrap,
                   msg.empty() ? QString("a job is running...") : QString::fromStdString(msg));
    }
}

std::string ViewportWidget::state_signature() const {
    std::ostringstream s;
    s.precision(17);
    for (auto& vp : view_->viewports()) {
        for (double v : vp.camera->view_matrix()) s << v << ',';
        for (double v : vp.camera->projection_matrix()) s << v << ',';
        s << vp.renderer << '|' << uint32_t(vp.draw_mode) << '|';
        for (auto& pp : vp.post_processors) s << pp << ';';
        for (float c : vp.background) s << c << ',';
    }
    s << view_->samples();
    return s.str();
}

void ViewportWidget::watch() {
    if (gl_ready_ && state_signature() != painted_signature_) update();
}

void ViewportWidget::set_active(int i) {
    if (i < 0 || size_t(i) >= count() || i == active_) return;
    active_ = i;
    update();
    Q_EMIT active_changed(i);
}

void ViewportWidget::set_layout(of::Layout layout) {
    view_->set_layout(layout);
    if (size_t(active_) >= count()) active_ = 0;
    refresh_bounds();
    update();
    Q_EMIT layout_changed();
    Q_EMIT active_changed(active_);
}

QRectF ViewportWidget::viewport_rect(size_t i) const {
    const of::ViewportRect& r = view_->viewports().at(i).rect;
    double dpr = devicePixelRatioF();
    return QRectF(r.x / dpr, r.y / dpr, r.width / dpr, r.height / dpr);
}

int ViewportWidget::viewport_at(QPointF pos) const {
    for (size_t i = 0; i < count(); ++i)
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
    QOpenGLWidget::keyPressEvent(e);
}

}  // namespace ofapp
