#pragma once
// Python bindings of the app's objects: viewports (ViewportCore, the `_v`
// of openflipper.app.AppView), the window handle (of.app.window) and the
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

void bind_viewport_core(pybind11::module_& m);  // viewport_bindings.cpp
void bind_window(pybind11::module_& m);         // window_bindings.cpp
void bind_test_hooks(pybind11::module_& m);     // test_hooks.cpp
void bind_device_input(pybind11::module_& m);   // device_input.cpp: synthetic mouse and key input

}  // namespace ofapp
