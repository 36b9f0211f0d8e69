#pragma once
// Python bindings of the app's objects: the window's view (WindowView, the
// `_v` of of.app.view), the window handle (of.app.window) and the
// test hooks (of.app.test). One bind_* per file.
#include <pybind11/pybind11.h>
#include <string>

class QWidget;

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
struct PanelHandle {  // a panel of the window's ScriptUi, by id
    Application* app;
    int id;
};

// The widget `name` of a script panel (object name, or a button's text); throws py::key_error listing the names.
QWidget* find_panel_widget(Application* app, int panel, const std::string& name);  // ui_bindings.cpp

void bind_window_view(pybind11::module_& m);    // window_view_bindings.cpp
void bind_window(pybind11::module_& m);         // window_bindings.cpp
void bind_script_ui(pybind11::module_& m, pybind11::class_<WindowHandle>& window);  // ui_bindings.cpp: load_ui, add_toolbox, ...
void bind_test_hooks(pybind11::module_& m);     // test_hooks.cpp
void bind_timeline(pybind11::module_& m);       // timeline_bindings.cpp

}  // namespace ofapp
