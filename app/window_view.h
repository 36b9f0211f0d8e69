#pragma once
// WindowView: the window's of::View (its 1, 2 or 4 viewports) behind the
// interface openflipper.view.View expects of its C++ view (`View._v`, the
// same as _core._View's): layout, viewports' cameras, renderers, draw
// modes, post-processors, backgrounds, render, read_color / read_depth of
// the whole 3D area. of.app.view is a View over it, so headless views and
// the app share one model.

namespace ofapp {

class Application;

struct WindowView {
    Application* app;
};

}  // namespace ofapp
