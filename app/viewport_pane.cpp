#include "viewport_pane.h"

#include <QPainter>

#include "openflipper/render/context.h"
#include "viewport_widget.h"

namespace ofapp {

ViewportPane::ViewportPane(ViewportWidget& owner, int index, QWidget* parent) : QOpenGLWidget(parent), owner_(owner), index_(index) {
    setObjectName(QString("viewport %1").arg(index));
    setMouseTracking(true);     // the sphere cursor follows the mouse
    setFocusPolicy(Qt::NoFocus);  // keys go to ViewportWidget, like the mouse (events this pane ignores go to its parents)
    setMinimumSize(16, 16);
}

ViewportPane::~ViewportPane() {
    if (fbo_ && context()) {
        makeCurrent();
        glDeleteFramebuffers(1, &fbo_);
        doneCurrent();
    }
}

void ViewportPane::initializeGL() {
    initializeOpenGLFunctions();
    glGenFramebuffers(1, &fbo_);
}

void ViewportPane::resizeGL(int, int) { owner_.pane_resized(); }

void ViewportPane::paintGL() {
#if QT_VERSION >= QT_VERSION_CHECK(6, 5, 0)
    // A stereo format: Qt calls paintGL once per buffer and presents them in GL_BACK_LEFT / GL_BACK_RIGHT.
    unsigned texture = owner_.quad_buffer(size_t(index_))
                           ? owner_.eye_texture(currentTargetBuffer() == LeftBuffer ? of::Eye::Left : of::Eye::Right)
                           : owner_.frame_texture();
#else
    unsigned texture = owner_.frame_texture();  // renders the view first if this frame has not been rendered yet
#endif
    makeCurrent();                              // rendering made the render context current
    GLuint target = defaultFramebufferObject();
    of::ViewportRect r = owner_.view().viewport(size_t(index_)).rect;
    if (texture && r.width > 0 && r.height > 0) {
        int full_h = owner_.view().height();
        glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
        glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
        // The target's rows run bottom-up, the rect's top-down.
        glBlitFramebuffer(r.x, full_h - r.y - r.height, r.x + r.width, full_h - r.y, 0, 0, r.width, r.height, GL_COLOR_BUFFER_BIT,
                          GL_NEAREST);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
        glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, 0, 0);
        // The render's colours are final, but blended lines leave its alpha below 1, and Qt composes
        // the pane over the window with that alpha: the pane is opaque.
        glBindFramebuffer(GL_FRAMEBUFFER, target);
        glDisable(GL_SCISSOR_TEST);
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
        glClearColor(0.f, 0.f, 0.f, 1.f);
        glClear(GL_COLOR_BUFFER_BIT);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    } else {
        glBindFramebuffer(GL_FRAMEBUFFER, target);
        glClearColor(0.3f, 0.3f, 0.3f, 1.f);
        glClear(GL_COLOR_BUFFER_BIT);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, target);
    QPainter p(this);
    owner_.paint_overlay(p, index_, QRectF(rect()));
}

}  // namespace ofapp
