#pragma once
// Mouse and keyboard navigation of a camera, the same for the app's
// viewports and for input sent to a headless view (View.send_input):
//   left drag: orbit about the center    middle drag / shift+left drag: pan
//   right drag (vertical) / wheel: zoom  A: view all (the caller: it needs bounds)
//   arrow keys: orbit by 10 degrees (shift: pan 20 px)   +/-: zoom
#include "openflipper/core/input_event.h"
#include "openflipper/scenegraph/camera.h"

namespace of {

enum class DragKind { None, Orbit, Pan, Zoom };

// What a drag started with this button and these modifiers (modifier:: bits) does.
DragKind drag_kind(MouseButton button, unsigned modifiers);
// Applies a drag step of (dx, dy) pixels (y down).
void apply_drag(Camera& cam, DragKind kind, double dx, double dy);
// Wheel steps (positive away from the user: zoom in).
void apply_wheel(Camera& cam, double steps);
// A navigation key (key:: codes); false when the key is not one.
bool apply_key(Camera& cam, int key, unsigned modifiers);

// The navigation state of one view: feed it the events no interceptor took.
class Navigator {
public:
    // True when the event changed the camera (or started / ended a drag).
    bool handle(Camera& cam, const InputEvent& e);
    DragKind dragging() const { return drag_; }

private:
    DragKind drag_ = DragKind::None;
    int viewport_ = -1;
    double last_x_ = 0, last_y_ = 0;
};

}  // namespace of
