#pragma once
// Synthetic input: an of::InputEvent (a device mapped to mouse and keys, a
// script) delivered to the window's viewports as the Qt event a mouse or
// keyboard would give, so interceptors, the selection tools and navigation
// see it exactly as they see a person's input. Its source travels with it
// (SyntheticSource), so interceptors can tell a device from the mouse.
// of.app.view.send_input(event) calls it (window_view_bindings.cpp).
#include "openflipper/core/input_event.h"

namespace ofapp {

class Application;

// On the GUI thread; throws IndexOutOfRange for a viewport the layout does not have.
void deliver_input(Application& app, const of::InputEvent& e);

}  // namespace ofapp
