#pragma once
// Mouse and keyboard navigation of one viewport's camera: Qt's input on the
// core's navigation (openflipper/scenegraph/navigation.h, the same for
// headless views), and Qt events as the core's InputEvent for interceptors.
#include <QPoint>
#include <Qt>
#include <string>

#include "openflipper/core/input_event.h"
#include "openflipper/scenegraph/navigation.h"

class QKeyEvent;
class QMouseEvent;
class QWheelEvent;

namespace ofapp {

using of::DragKind;

// What a drag started with this button and these modifiers does.
inline DragKind drag_kind(Qt::MouseButton button, Qt::KeyboardModifiers mods) {
    return of::drag_kind(of::MouseButton(int(button)), unsigned(mods.toInt()));
}
// Applies a drag step of delta pixels (y down).
inline void apply_drag(of::Camera& cam, DragKind kind, QPointF d) { of::apply_drag(cam, kind, d.x(), d.y()); }
// Wheel steps (angleDelta / 120, positive away from the user: zoom in): of::apply_wheel.
using of::apply_wheel;
// A navigation key; false when the key is not one (A is handled by the caller: view all needs bounds).
inline bool apply_key(of::Camera& cam, int key, Qt::KeyboardModifiers mods) { return of::apply_key(cam, key, unsigned(mods.toInt())); }

// While one lives, the Qt events this thread delivers are synthetic ones from `source`
// (e.g. "device:pad"), which the InputEvents below carry instead of "mouse" / "keyboard".
class SyntheticSource {
public:
    explicit SyntheticSource(const std::string& source);
    ~SyntheticSource();
    SyntheticSource(const SyntheticSource&) = delete;
    SyntheticSource& operator=(const SyntheticSource&) = delete;

private:
    std::string source_;
    const std::string* previous_;
};

// Qt input as the core's InputEvent (viewport pixels) for the interceptors.
of::InputEvent input_event(of::InputEvent::Type type, const QMouseEvent& e, int viewport, QPointF viewport_pos);
of::InputEvent input_event(const QWheelEvent& e, int viewport, QPointF viewport_pos);
of::InputEvent input_event(of::InputEvent::Type type, const QKeyEvent& e, int viewport);

}  // namespace ofapp
