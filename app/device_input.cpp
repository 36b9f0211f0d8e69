#include "device_input.h"

#include <QApplication>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>
#include <cmath>

#include "application.h"
#include "main_window.h"
#include "navigation.h"
#include "openflipper/core/errors.h"
#include "viewport_widget.h"

namespace ofapp {

namespace {
Qt::MouseButtons held;  // buttons pressed by synthetic events (the GUI thread only)
}  // namespace

void deliver_input(Application& app, const of::InputEvent& e) {
    ViewportWidget& w = app.window().viewports();
    if (e.viewport < 0 || size_t(e.viewport) >= w.count())
        throw of::IndexOutOfRange("input for viewport " + std::to_string(e.viewport) + "; the window has " + std::to_string(w.count()));
    QRectF r = w.viewport_rect(size_t(e.viewport));
    QPointF local = r.topLeft() + QPointF(e.x, e.y) / w.devicePixelRatioF();
    QPointF global = w.mapToGlobal(local);
    auto button = Qt::MouseButton(int(e.button));
    auto mods = Qt::KeyboardModifiers(int(e.modifiers));
    SyntheticSource source(e.source);
    switch (e.type) {
        case of::InputEvent::Type::MousePress: {
            held |= button;
            QMouseEvent me(QEvent::MouseButtonPress, local, global, button, held, mods);
            QApplication::sendEvent(&w, &me);
            break;
        }
        case of::InputEvent::Type::MouseRelease: {
            held &= ~Qt::MouseButtons(button);
            QMouseEvent me(QEvent::MouseButtonRelease, local, global, button, held, mods);
            QApplication::sendEvent(&w, &me);
            break;
        }
        case of::InputEvent::Type::MouseMove: {
            QMouseEvent me(QEvent::MouseMove, local, global, Qt::NoButton, held, mods);
            QApplication::sendEvent(&w, &me);
            break;
        }
        case of::InputEvent::Type::Wheel: {
            QWheelEvent we(local, global, QPoint(), QPoint(0, int(std::lround(e.wheel_steps * 120))), held, mods, Qt::NoScrollPhase,
                           false);
            QApplication::sendEvent(&w, &we);
            break;
        }
        case of::InputEvent::Type::KeyPress:
        case of::InputEvent::Type::KeyRelease: {
            w.set_active(e.viewport);
            QKeyEvent ke(e.type == of::InputEvent::Type::KeyPress ? QEvent::KeyPress : QEvent::KeyRelease, e.key, mods);
            QApplication::sendEvent(&w, &ke);
            break;
        }
    }
}

}  // namespace ofapp
