#include "openflipper/scenegraph/navigation.h"

#include <cmath>

namespace of {

namespace {
constexpr double kDegPerPixel = 0.4;
constexpr double kZoomPerPixel = 0.01;
constexpr double kZoomPerStep = 1.15;
}  // namespace

DragKind drag_kind(MouseButton button, unsigned mods) {
    if (button == MouseButton::Left) return (mods & modifier::kShift) ? DragKind::Pan : DragKind::Orbit;
    if (button == MouseButton::Middle) return DragKind::Pan;
    if (button == MouseButton::Right) return DragKind::Zoom;
    return DragKind::None;
}

void apply_drag(Camera& cam, DragKind kind, double dx, double dy) {
    switch (kind) {
        case DragKind::Orbit: cam.orbit(dx * kDegPerPixel, dy * kDegPerPixel); break;
        case DragKind::Pan: cam.pan(dx, dy); break;
        case DragKind::Zoom: cam.zoom(std::exp(-dy * kZoomPerPixel)); break;
        case DragKind::None: break;
    }
}

void apply_wheel(Camera& cam, double steps) { cam.zoom(std::pow(kZoomPerStep, steps)); }

bool apply_key(Camera& cam, int k, unsigned mods) {
    bool shift = mods & modifier::kShift;
    switch (k) {
        case key::kLeft: shift ? cam.pan(-20, 0) : cam.orbit(-10, 0); return true;
        case key::kRight: shift ? cam.pan(20, 0) : cam.orbit(10, 0); return true;
        case key::kUp: shift ? cam.pan(0, -20) : cam.orbit(0, -10); return true;
        case key::kDown: shift ? cam.pan(0, 20) : cam.orbit(0, 10); return true;
        case key::kPlus:
        case key::kEqual: cam.zoom(kZoomPerStep); return true;
        case key::kMinus: cam.zoom(1.0 / kZoomPerStep); return true;
        default: return false;
    }
}

bool Navigator::handle(Camera& cam, const InputEvent& e) {
    switch (e.type) {
        case InputEvent::Type::MousePress:
            drag_ = drag_kind(e.button, e.modifiers);
            viewport_ = e.viewport;
            last_x_ = e.x;
            last_y_ = e.y;
            return drag_ != DragKind::None;
        case InputEvent::Type::MouseMove:
            if (drag_ == DragKind::None || e.viewport != viewport_) return false;
            apply_drag(cam, drag_, e.x - last_x_, e.y - last_y_);
            last_x_ = e.x;
            last_y_ = e.y;
            return true;
        case InputEvent::Type::MouseRelease: {
            bool was = drag_ != DragKind::None;
            drag_ = DragKind::None;
            viewport_ = -1;
            return was;
        }
        case InputEvent::Type::Wheel: apply_wheel(cam, e.wheel_steps); return true;
        case InputEvent::Type::KeyPress: return apply_key(cam, e.key, e.modifiers);
        case InputEvent::Type::KeyRelease: return false;
    }
    return false;
}

}  // namespace of
