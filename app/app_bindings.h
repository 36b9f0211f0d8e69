#pragma once
// Python bindings of the app's objects: the window's view (WindowView, the
// `_v` of of.app.view), the window handle (of.app.window) and the
// test hooks (of.app.test). One bind_* per file.
#include <pybind11/pybind11.h>

namespace ofapp {

class Application;

struct WindowHandle {
    Application* app;
};
struct TestHooks {
    Application* app;
};
struct TimelineHandle {
    Application* app;
};

void bind_window_view(pybind11::module_& m);    // window_view_bindings.cpp
void bind_window(pybind11::module_& m);         // window_bindings.cpp
void bind_test_hooks(pybind11::module_& m);     // test_hooks.cpp
void bind_timeline(pybind11::module_& m);       // timeline_bindings.cpp

}  // namespace ofapp
