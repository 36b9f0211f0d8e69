#pragma once
// ViewportCore: one viewport of the window behind the interface the Python
// View class expects of its C++ view (`View._v`): camera, renderer, draw
// mode, post-processors, background, render, read_color / read_depth. An
// openflipper.app.AppView wraps it, so of.app.views[i] has the headless
// view API on what the window shows. Its image is the viewport alone.
#include <cstddef>

namespace ofapp {

class Application;

struct ViewportCore {
    Application* app;
    size_t index;
};

}  // namespace ofapp
