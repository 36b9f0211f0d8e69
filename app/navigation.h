#pragma once
// Mouse and keyboard navigation of one viewport's camera:
//   left drag: orbit about the center    middle drag / shift+left drag: pan
//   right drag (vertical) / wheel: zoom  A: view all
//   arrow keys: orbit by 10 degrees (shift: pan 20 px)   +/-: zoom
#include <QPoint>
#include <Qt>

#include "openflipper/scenegraph/camera.h"

namespace ofapp {

enum class DragKind { None, Orbit, Pan, Zoom };

// What a drag started with this button and these modifiers does.
DragKind drag_kind(Qt::MouseButton button, Qt::KeyboardModifiers mods);
// Applies a drag step of delta pixels (y down).
void apply_drag(of::Camera& cam, DragKind kind, QPointF delta);
// Wheel steps (angleDelta / 120, positive away from the user: zoom in).
void apply_wheel(of::Camera& cam, double steps);
// A navigation key; false when the key is not one (A is handled by the caller: view all needs bounds).
bool apply_key(of::Camera& cam, int key, Qt::KeyboardModifiers mods);

}  // namespace ofapp
