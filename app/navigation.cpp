#include "navigation.h"

#include <cmath>

namespace ofapp {

namespace {
constexpr double kDegPerPixel = 0.4;
constexpr double kZoomPerPixel = 0.01;
constexpr double kZoomPerStep = 1.15;
}  // namespace

DragKind drag_kind(Qt::MouseButton button, Qt::KeyboardModifiers mods) {
    if (button == Qt::LeftButton) return (mods & Qt::ShiftModifier) ? DragKind::Pan : DragKind::Orbit;
    if (button == Qt::MiddleButton) return DragKind::Pan;
    if (button == Qt::RightButton) return DragKind::Zoom;
    return DragKind::None;
}

void apply_drag(of::Camera& cam, DragKind kind, QPointF d) {
    switch (kind) {
        case DragKind::Orbit: cam.orbit(d.x() * kDegPerPixel, d.y() * kDegPerPixel); break;
        case DragKind::Pan: cam.pan(d.x(), d.y()); break;
        case DragKind::Zoom: cam.zoom(std::exp(-d.y() * kZoomPerPixel)); break;
        case DragKind::None: break;
    }
}

void apply_wheel(of::Camera& cam, double steps) { cam.zoom(std::pow(kZoomPerStep, steps)); }

bool apply_key(of::Camera& cam, int key, Qt::KeyboardModifiers mods) {
    bool shift = mods & Qt::ShiftModifier;
    switch (key) {
        case Qt::Key_Left: shift ? cam.pan(-20, 0) : cam.orbit(-10, 0); return true;
        case Qt::Key_Right: shift ? cam.pan(20, 0) : cam.orbit(10, 0); return true;
        case Qt::Key_Up: shift ? cam.pan(0, -20) : cam.orbit(0, -10); return true;
        case Qt::Key_Down: shift ? cam.pan(0, 20) : cam.orbit(0, 10); return true;
        case Qt::Key_Plus:
        case Qt::Key_Equal: cam.zoom(kZoomPerStep); return true;
        case Qt::Key_Minus: cam.zoom(1.0 / kZoomPerStep); return true;
        default: return false;
    }
}

}  // namespace ofapp
